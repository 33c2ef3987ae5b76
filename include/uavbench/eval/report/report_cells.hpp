#pragma once

#include <functional>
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

// One section of a report: the cells it takes, and what writes it from
// them (its tables into the report's CSV files as it goes).
struct ReportSection {
  enum class Takes {
    kPathCells,        // cells with a path to replay and track: UAV scenes
    kLocomotionCells,  // cells with a locomotion result: MuJoCo tasks
  };
  Takes takes;
  std::function<std::string(const std::vector<CellResult>&)> write;
};

// The sections in order, each given the cells of `cells` it takes. A
// MuJoCo cell has no path, tracking or UAV training curve, so it has
// sections of its own and the others see the cells with a path only. A
// section that takes no cell is left out, except that a report of no cells
// at all shows the path sections, which say so.
std::string write_sections(const std::vector<ReportSection>& sections, const std::vector<CellResult>& cells);

}  // namespace report
}  // namespace uavbench
