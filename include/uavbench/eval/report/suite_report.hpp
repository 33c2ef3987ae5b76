#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench {

// Writes DIR/report.md, DIR/tables/*.csv and DIR/figures/*.{png,svg}.
// Returns the path of report.md.
std::string write_suite_report(const std::string& dir);

// Methods of another suite whose finished cells a report shows beside its
// own, read where they are: a paper baseline beside new methods without
// rerunning it (`uavbench report DIR --with OTHER_DIR:METHOD,...`).
struct ReusedCells {
  std::string dir;                   // the other suite's output directory
  std::vector<std::string> methods;  // its suite labels; none that the report's own rows have
};

// A report on part of a suite, written elsewhere: e.g. only the learners on
// two scenes of the paper suite (results/learning/ is made that way).
struct ReportRequest {
  std::string dir;                   // the suite output directory
  std::string out;                   // where report.md, tables/, figures/ go; empty: dir
  std::vector<std::string> scenes;   // empty: every scene
  std::vector<std::string> methods;  // suite labels; empty: every method
  // Rows of other suites, on the scenes this report has (and --scenes keeps).
  std::vector<ReusedCells> with;
};
std::string write_suite_report(const ReportRequest& request);

}  // namespace uavbench
