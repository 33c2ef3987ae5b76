#pragma once

// The clean-landing rates of the generalisation report with the statistics
// a reviewer asks for (docs/generalisation.md, "Statistics"): pooled over
// every query of every seed with its 95% Wilson interval, and with the seed
// as the unit of replication (mean ± sample std over the seeds' rates, and
// each seed's rate); each for all queries, the easy ones and the hard ones.

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

enum class QueryPart { kAll, kEasy, kHard };

// One part of the queries over a method's cells.
struct CleanRates {
  int clean = 0;  // pooled over the cells
  int asked = 0;
  std::vector<double> seed_rates;  // per cell, in order; a cell without the split gives none
  double rate() const;             // clean / asked; NaN when nothing was asked
};

// A cell's queries of `part`; kEasy and kHard count nothing for a cell
// without the split (CellResult::query_easy empty).
CleanRates clean_rates(const std::vector<const CellResult*>& cells, QueryPart part);

// "28.5% (171/600) [25.0, 32.2]": the pooled rate, its count and its
// Wilson interval in percent; "–" when nothing was asked.
std::string pooled_rate_text(const CleanRates& rates);

// "28.5 ± 3.1% (25.0, 30.5, 30.0)": mean ± std of the seeds' rates and the
// rates, in percent; the one rate alone for one seed; "–" without seeds.
std::string seed_rates_text(const CleanRates& rates);

// The CSV fields of a part, after a comma each:
// PREFIX_queries, PREFIX_clean, PREFIX_clean_rate, PREFIX_ci95_low,
// PREFIX_ci95_high, PREFIX_seed_mean, PREFIX_seed_std, PREFIX_seeds
// (the seeds' rates joined by ';').
std::string clean_rates_csv_header(const std::string& prefix);
std::string clean_rates_csv(const CleanRates& rates);

}  // namespace uavbench::report
