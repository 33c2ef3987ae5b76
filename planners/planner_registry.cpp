#include "uavbench/planners/planner_registry.hpp"

#include "uavbench/env/error.hpp"

namespace uavbench {

const std::vector<PlannerInfo>& planner_registry() {
  // One line per planner: name, description, factory.
  static const std::vector<PlannerInfo> planners = {
  };
  return planners;
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  std::string known;
  for (const PlannerInfo& info : planner_registry()) {
    if (info.name == name) return info.make();
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw InputError("unknown planner '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
}

}  // namespace uavbench
