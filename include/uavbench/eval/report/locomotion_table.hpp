#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// The machine a report is made on, which the learning-time table names:
// run.json records no processor, so the report reads its own host's.
struct ReportMachine {
  std::string host;  // gethostname()
  std::string cpu;   // /proc/cpuinfo's first "model name"; "" when unknown
};
ReportMachine this_machine();

// The tables of the report's "MuJoCo locomotion" section (docs/mujoco.md,
// "In suites and reports"), from the cells on MuJoCo tasks (others are
// left out), per task and method over seeds:
//  - returns: the final evaluation's mean return (mean over seeds, and
//    min–max), the best evaluation, the SB3 zoo's SAC and TD3 at 1 M steps
//    beside them and ours as a percentage of the zoo's (SAC and TD3 of the
//    same algorithm, any other agent of SAC, labelled so), the steps run;
//  - velocity goals: the final mean |v - v*| per method;
//  - learning time beside the paper's Table III: hours per run, environment
//    steps per second, time per update, the share in MuJoCo, the machine.
// Markdown ("" without MuJoCo cells); `csv` (tables/locomotion.csv) and
// `time_csv` (tables/locomotion_time.csv) get the same rows unformatted.
std::string locomotion_section(const std::vector<CellResult>& cells, const ReportMachine& machine, std::string* csv,
                               std::string* time_csv);

}  // namespace uavbench::report
