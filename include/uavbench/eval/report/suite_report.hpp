#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/report/report_cells.hpp"

namespace uavbench {

// Writes DIR/report.md, DIR/tables/*.csv and DIR/figures/*.{png,svg}.
// Returns the path of report.md.
std::string write_suite_report(const std::string& dir);

// The report on part of a suite, with rows of others (report_cells.hpp).
std::string write_suite_report(const ReportRequest& request);

}  // namespace uavbench
