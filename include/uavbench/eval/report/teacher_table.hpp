#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// Learners taught by demonstrations against their teachers (docs/learners.md,
// "Demonstrations"): per cell, the best demonstration's return replayed on
// the scene's own (where every score is taken), the learner's final path,
// and whether the learner ends better than its teacher (it lands clean, and
// higher than the teacher or where the teacher does not land clean); per
// method and scene, on how many seeds it does. Markdown, and one CSV row
// per cell in `csv` (left empty when no cell learned from a demonstration).
std::string teacher_section(const std::vector<CellResult>& results, std::string* csv);

}  // namespace uavbench::report
