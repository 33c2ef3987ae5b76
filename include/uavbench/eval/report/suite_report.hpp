#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench {

// Writes DIR/report.md, DIR/tables/*.csv and DIR/figures/*.{png,svg}.
// Returns the path of report.md.
std::string write_suite_report(const std::string& dir);

// A report on part of a suite, written elsewhere: e.g. only the learners on
// two scenes of the paper suite (results/learning/ is made that way).
struct ReportRequest {
  std::string dir;                   // the suite output directory
  std::string out;                   // where report.md, tables/, figures/ go; empty: dir
  std::vector<std::string> scenes;   // empty: every scene
  std::vector<std::string> methods;  // suite labels; empty: every method
};
std::string write_suite_report(const ReportRequest& request);

}  // namespace uavbench
