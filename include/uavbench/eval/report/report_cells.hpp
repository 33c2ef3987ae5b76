#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench {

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

namespace report {

// Which cells a report shows: its own (--scenes, --methods) and those it
// reuses from other suites (--with).

// Whether a --scenes or --methods list takes `name` (an empty list takes all).
bool listed(const std::vector<std::string>& names, const std::string& name);

// `names` one after another, `separator` between them.
std::string joined(const std::vector<std::string>& names, const std::string& separator);

// The cells of `results` whose scene and method the request lists; a listed
// name that the suite does not have is refused (a typo, not an empty table).
std::vector<CellResult> select_cells(std::vector<CellResult> results, const ReportRequest& request);

// The cells of every --with source on the scenes of `own` (the selected own
// cells), made to sit among them: dirs relative to request.dir, the own
// cells' scene indices, method indices after every method the suite has
// (`own_all`, before selection). A label that names no row, or two, is refused.
std::vector<CellResult> reused_cells(const ReportRequest& request, const std::vector<CellResult>& own_all,
                                     const std::vector<CellResult>& own);

// Where the rows of each --with source come from, so that no reader takes
// them for runs of this suite.
std::string reused_section(const ReportRequest& request, const std::vector<CellResult>& reused);

}  // namespace report
}  // namespace uavbench
