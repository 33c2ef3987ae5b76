#include "uavbench/planners/zero_torque_planner.hpp"

#include <chrono>

#include "uavbench/env/replay.hpp"

namespace uavbench {

ZeroTorquePlanner::ZeroTorquePlanner() {
  settings_.declare("torque", &torque_, "constant torque held from start to landing (0: the straight flight)", -100.0,
                    100.0);
}

PlanResult ZeroTorquePlanner::plan(const Scene& scene, const PlanBudget& /*budget*/, std::uint64_t /*seed*/) {
  const auto begin = std::chrono::steady_clock::now();
  PlanResult result;
  // fly() stops at the first terminal state, so more torques than steps is harmless.
  const Flight flight = fly(scene, std::vector<double>(scene.max_steps(), torque_));
  result.path = flight.path;
  result.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  result.statistics["steps"] = flight.steps;
  if (flight.success && !flight.collided) {
    result.status = PlanStatus::kExactSolution;
    result.time_to_first_solution_s = result.planning_time_s;
  } else {
    result.status = PlanStatus::kApproximateSolution;
    result.message = flight.success ? "no solution: the constant-torque flight lands but collides"
                                    : "no solution: the constant-torque flight misses the landing square";
  }
  return result;
}

}  // namespace uavbench
