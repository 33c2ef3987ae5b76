#pragma once

// Time profiles (docs/generalisation.md, "Time profiles"): a planner given
// at several time limits on one scene's queries (planner entries of the
// suite with the same planner and different `time_limit`, each its own
// label), its clean landings and mean return against its time per query,
// and the break-even of every learner against the planner's plateau
// budget: the cheapest that lands within kPlateauPoints of its best
// budget's clean-landing rate.

#include <filesystem>
#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// Percentage points below the best budget's rate that still count as on the plateau.
inline constexpr double kPlateauPoints = 1.0;

// One budget of a planner: its method's cells, pooled.
struct BudgetPoint {
  std::string method;  // the suite's label
  double time_limit_s = 0.0;
  int clean = 0;
  int asked = 0;
  double mean_return = 0.0;  // over the answered queries
  double answer_s_median = 0.0;
  double answer_s_mean = 0.0;
  double rate() const;
};

// A planner at two or more budgets, cheapest first; `plateau` indexes the
// cheapest budget whose rate is at least the best's minus kPlateauPoints.
struct TimeProfile {
  std::string planner;  // the registered name
  std::vector<BudgetPoint> budgets;
  std::size_t plateau = 0;
};

// The time profiles among one scene's cells with queries: each planner
// name met at two or more distinct time limits, in order of first
// appearance; none when no planner is.
std::vector<TimeProfile> time_profiles(const std::vector<const CellResult*>& scene_cells);

// The section of a scene's profiles: the table of every budget and the
// learners' break-even against each plateau budget (markdown; "" without
// profiles). `csv` gets one row per budget (time_profiles.csv), `versus_csv`
// one per learner and planner (time_profile_break_even.csv), each header
// written once by the caller (the *_header() below).
std::string time_profile_section(const std::string& scene, const std::vector<const CellResult*>& scene_cells,
                                 std::string* csv, std::string* versus_csv);
std::string time_profile_csv_header();
std::string time_profile_break_even_csv_header();

// The figure of a scene's profiles (clean landings with their 95% Wilson
// interval, and mean return, against the median and the mean time per
// query, one line per planner) into OUT/figures; its name, "" without profiles.
std::string time_profile_figure(const std::filesystem::path& out, const std::string& scene,
                                const std::vector<const CellResult*>& scene_cells);

}  // namespace uavbench::report
