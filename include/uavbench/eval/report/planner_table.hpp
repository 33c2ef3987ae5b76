#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// The planners in detail, per scene: how often each lands clean, the median
// and best return of its clean landings, the median planning time and time
// to its first landing path (an anytime planner spends the whole limit
// after finding it), how far a Dubins planner's flown path strays from its
// geometric one, and the planners' own status words. Markdown, and the
// same as CSV rows in `csv` (left empty when the cells hold no planner).
std::string planner_section(const std::vector<CellResult>& results, std::string* csv);

}  // namespace uavbench::report
