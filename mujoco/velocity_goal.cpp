#include "uavbench/mujoco/velocity_goal.hpp"

#include <cmath>

#include "uavbench/core/error.hpp"

namespace uavbench::mujoco {

VelocityGoalRange velocity_goal_range(const std::string& task) {
  if (task == "hopper") return {0.0, 2.0};
  if (task == "walker2d") return {0.0, 3.0};
  if (task == "halfcheetah") return {0.0, 6.0};
  if (task == "ant") return {0.0, 3.0};
  throw InputError("velocity goals: no range for task '" + task + "' (known: ant, halfcheetah, hopper, walker2d)");
}

double velocity_tracking_reward(double velocity, double target) { return -std::abs(velocity - target); }

double velocity_goal_reward(const RewardTerms& terms, double velocity, double target) {
  return velocity_tracking_reward(velocity, target) + terms.healthy - terms.control_cost - terms.contact_cost;
}

}  // namespace uavbench::mujoco
