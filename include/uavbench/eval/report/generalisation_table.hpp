#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// The generalisation table (docs/generalisation.md), per scene whose cells
// answered a query file: per method, over its seeds, the clean landing rate
// on the queries (and its worst seed), the mean return and the mean gap to
// the best answer any cell gave to each query, the return relative to the
// reference planner on the queries both answered, the time per answer
// (median, p95), the tracking RMS, the time paid in total (training, or
// planning every query) and, for a learner, the number of queries after
// which its training is repaid against the reference planner. The reference
// is the planner with the most clean landings (then the higher return).
// Then the learners seed by seed, and every learner against every planner
// (return relative to it, break-even against it). Markdown; `tables` gets
// the same rows as CSV (left empty without query cells).
struct GeneralisationCsv {
  std::string methods;          // generalisation.csv
  std::string seeds;            // generalisation_seeds.csv
  std::string versus_planners;  // generalisation_vs_planners.csv
  std::string time_profiles;    // time_profiles.csv (time_profile.hpp); empty without profiles
  std::string time_profile_break_even;  // time_profile_break_even.csv
  // The scenes' further query files K = 2, 3, ... (queries-K/), at K - 2:
  // the same tables, written as generalisation-K.csv and so on.
  std::vector<GeneralisationCsv> further{};
};
// `results` with a cell LABEL+fallback after the cells of each learner
// with a fallback (queries-fallback/; the same scene and label), in the
// suite's order: its answers, and in its compute the planner's seconds.
std::vector<CellResult> with_fallback_cells(const std::vector<CellResult>& results);

// The section: the scenes' first query file (queries/), then a section per
// further file K (queries-K/; docs/generalisation.md, "Several query
// files") with the same tables, each scene headed by its file's name.
std::string generalisation_section(const std::vector<CellResult>& results, GeneralisationCsv* tables);

// The cells as answering query file `file_number` (1: themselves; K > 1:
// their further_query_files[K - 2], the cells without it left out).
std::vector<CellResult> cells_on_query_file(const std::vector<CellResult>& results, std::size_t file_number);
// The most query files any cell answered (0 without queries).
std::size_t query_file_count(const std::vector<CellResult>& results);

}  // namespace uavbench::report
