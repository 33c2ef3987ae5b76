#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "uavbench/planners/planner.hpp"

namespace uavbench {

struct PlannerInfo {
  std::string name;         // as on the command line, e.g. "sst"
  std::string description;  // one line for `uavbench planners`
  std::function<std::unique_ptr<Planner>()> make;
};

// The one list of planners, read by the CLI, the suites and the benchmarks.
const std::vector<PlannerInfo>& planner_registry();

// InputError naming the known planners when `name` is not one of them.
std::unique_ptr<Planner> make_planner(const std::string& name);

}  // namespace uavbench
