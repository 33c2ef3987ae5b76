#pragma once

#include <string>
#include <vector>

#include "uavbench/planners/planner_registry.hpp"

namespace uavbench::testing {

// The OMPL planners of the registry (the NLopt ones have their own tests).
inline std::vector<std::string> ompl_planner_names() {
  std::vector<std::string> names;
  for (const PlannerRegistry::Entry& info : PlannerRegistry::instance().entries()) {
    if (info.name.rfind("ompl-", 0) == 0 || info.name.rfind("dubins-", 0) == 0) names.push_back(info.name);
  }
  return names;
}

inline std::string walled_goal_scene() { return std::string(UAVBENCH_SOURCE_DIR) + "/tests/planners/ompl/walled_goal.yaml"; }

}  // namespace uavbench::testing
