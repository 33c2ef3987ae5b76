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
  // fly() stops at the first terminal state, so more torques than steps is harmless.
  const Flight flight = fly(scene, std::vector<double>(scene.max_steps(), torque_));
  return result_of_flight(flight, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(),
                          "constant-torque");
}

}  // namespace uavbench
