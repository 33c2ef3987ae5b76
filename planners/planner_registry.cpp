#include "uavbench/planners/planner_registry.hpp"

#include "uavbench/env/error.hpp"
#include "uavbench/planners/trajectory_optimizer.hpp"

namespace uavbench {

const std::vector<PlannerInfo>& planner_registry() {
  // One line per planner: name, description, factory.
  static const std::vector<PlannerInfo> planners = {
      {"nlopt-slsqp", "NLopt LD_SLSQP direct shooting, adjoint gradients",
       [] { return std::make_unique<TrajectoryOptimizer>("slsqp"); }},
      {"nlopt-mma", "NLopt LD_MMA direct shooting, adjoint gradients",
       [] { return std::make_unique<TrajectoryOptimizer>("mma"); }},
      {"nlopt-cobyla", "NLopt LN_COBYLA direct shooting on 20 torque knots, derivative-free",
       [] { return std::make_unique<TrajectoryOptimizer>("cobyla"); }},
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
