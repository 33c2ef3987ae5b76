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
};
// `results` with a cell LABEL+fallback after the cells of each learner
// with a fallback (queries-fallback/; the same scene and label), in the
// suite's order: its answers, and in its compute the planner's seconds.
std::vector<CellResult> with_fallback_cells(const std::vector<CellResult>& results);

std::string generalisation_section(const std::vector<CellResult>& results, GeneralisationCsv* tables);

}  // namespace uavbench::report
