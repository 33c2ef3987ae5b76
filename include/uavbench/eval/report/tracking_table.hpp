#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// Cell by cell, whether the tilted hexarotor flew the cell's path and, if
// not, why (a collision, the tilt or rotor limits, errors past the paper's
// "negligible" bar of Fig. 7). Markdown, and the same as CSV rows in `csv`.
std::string tracking_section(const std::vector<CellResult>& cells, std::string* csv);

}  // namespace uavbench::report
