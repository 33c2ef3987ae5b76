#include "uavbench/planners/planner_registry.hpp"

#include "uavbench/core/error.hpp"
#include "uavbench/planners/dubins_planner.hpp"
#include "uavbench/planners/ompl_control_planner.hpp"
#include "uavbench/planners/trajectory_optimizer.hpp"
#include "uavbench/planners/zero_torque_planner.hpp"

namespace uavbench {

const std::vector<PlannerInfo>& planner_registry() {
  // One line per planner: name, description, factory.
  static const std::vector<PlannerInfo> planners = {
      {"zero-torque", "constant (zero) torque from the start: the paper's straight reference flight",
       [] { return std::make_unique<ZeroTorquePlanner>(); }},
      {"ompl-rrt", "OMPL control RRT on the exact kinematics, stops at the first landing path",
       [] { return std::make_unique<OmplControlPlanner>(OmplControlPlanner::Algorithm::kRrt); }},
      {"ompl-sst", "OMPL control SST minimising the negative return, anytime (uses the whole time limit)",
       [] { return std::make_unique<OmplControlPlanner>(OmplControlPlanner::Algorithm::kSst); }},
      {"ompl-kpiece1", "OMPL control KPIECE1 on the (x, y) projection, stops at the first landing path",
       [] { return std::make_unique<OmplControlPlanner>(OmplControlPlanner::Algorithm::kKpiece1); }},
      {"ompl-est", "OMPL control EST on the (x, y) projection, stops at the first landing path",
       [] { return std::make_unique<OmplControlPlanner>(OmplControlPlanner::Algorithm::kEst); }},
      {"ompl-pdst", "OMPL control PDST on the (x, y) projection, stops at the first landing path",
       [] { return std::make_unique<OmplControlPlanner>(OmplControlPlanner::Algorithm::kPdst); }},
      {"dubins-rrtstar", "OMPL geometric RRT* on a Dubins space, tracked by pure pursuit, anytime",
       [] { return std::make_unique<DubinsPlanner>(DubinsPlanner::Algorithm::kRrtStar); }},
      {"dubins-bitstar", "OMPL geometric BIT* on a Dubins space, tracked by pure pursuit, anytime",
       [] { return std::make_unique<DubinsPlanner>(DubinsPlanner::Algorithm::kBitStar); }},
      {"dubins-abitstar", "OMPL geometric ABIT* on a Dubins space, tracked by pure pursuit, anytime",
       [] { return std::make_unique<DubinsPlanner>(DubinsPlanner::Algorithm::kAbitStar); }},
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
