#include "uavbench/planners/planner_registry.hpp"

#include "uavbench/planners/dubins_planner.hpp"
#include "uavbench/planners/ompl_control_planner.hpp"
#include "uavbench/planners/trajectory_optimizer.hpp"
#include "uavbench/planners/zero_torque_planner.hpp"

namespace uavbench {

namespace {

// An entry named by its planner's name(), so that the name is written once,
// in the planner's class.
template <typename PlannerType, typename... Arguments>
PlannerRegistry::Entry entry(const std::string& summary, Arguments... arguments) {
  auto make = [=]() -> std::unique_ptr<Planner> { return std::make_unique<PlannerType>(arguments...); };
  return {make()->name(), summary, make};
}

// A planner that flies without aiming at the goal.
PlannerRegistry::Entry without_goal(PlannerRegistry::Entry entry) {
  entry.capabilities.needs_goal_region = false;
  return entry;
}

}  // namespace

std::vector<PlannerRegistry::Entry> RegistryTraits<Planner>::builtins() {
  using Ompl = OmplControlPlanner::Algorithm;
  using Dubins = DubinsPlanner::Algorithm;
  // To add a planner: write its file (docs/adding-a-planner.md) and add one line here.
  return {
      without_goal(entry<ZeroTorquePlanner>("constant (zero) torque from the start: the paper's straight reference flight")),
      entry<OmplControlPlanner>("OMPL control RRT on the exact kinematics, stops at the first landing path", Ompl::kRrt),
      entry<OmplControlPlanner>("OMPL control SST minimising the negative return, anytime (uses the whole time limit)",
                                Ompl::kSst),
      entry<OmplControlPlanner>("OMPL control KPIECE1 on the (x, y) projection, stops at the first landing path",
                                Ompl::kKpiece1),
      entry<OmplControlPlanner>("OMPL control EST on the (x, y) projection, stops at the first landing path", Ompl::kEst),
      entry<OmplControlPlanner>("OMPL control PDST on the (x, y) projection, stops at the first landing path",
                                Ompl::kPdst),
      entry<DubinsPlanner>("OMPL geometric RRT* on a Dubins space, tracked by pure pursuit, anytime", Dubins::kRrtStar),
      entry<DubinsPlanner>("OMPL geometric BIT* on a Dubins space, tracked by pure pursuit, anytime", Dubins::kBitStar),
      entry<DubinsPlanner>("OMPL geometric ABIT* on a Dubins space, tracked by pure pursuit, anytime", Dubins::kAbitStar),
      entry<DubinsPlanner>("OMPL geometric SST on a Dubins space, tracked by pure pursuit, anytime", Dubins::kSst),
      entry<TrajectoryOptimizer>("NLopt LD_SLSQP direct shooting, adjoint gradients", std::string("slsqp")),
      entry<TrajectoryOptimizer>("NLopt LD_MMA direct shooting, adjoint gradients", std::string("mma")),
      entry<TrajectoryOptimizer>("NLopt LN_COBYLA direct shooting on 20 torque knots, derivative-free",
                                 std::string("cobyla")),
  };
}

}  // namespace uavbench
