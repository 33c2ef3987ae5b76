#pragma once

// The goal-conditioned variant of a locomotion task (docs/mujoco.md,
// "Velocity goals"): each episode draws a target forward velocity v*, the
// policy sees it as one more observation, and the reward's forward term
// becomes a tracking term, so that the achieved goal of a step is simply
// the velocity measured over it. The paper runs SACHER on MuJoCo without
// saying what its goal was; this is ours. Healthy reward, control cost and
// termination are the task's own, so HER can relabel a step by swapping
// the tracking term only.

#include <string>

#include "uavbench/mujoco/mujoco_environment.hpp"

namespace uavbench::mujoco {

struct VelocityGoalRange {
  double low = 0.0;   // m/s
  double high = 0.0;  // m/s
};

// Each task's range of target velocities: from standing still to about
// what a trained SAC runs at in the task's first few hundred thousand steps,
// so that every target can be reached by a policy of the experiment's size.
VelocityGoalRange velocity_goal_range(const std::string& task);

// The term that replaces `forward`: -|v - v*| (m/s), zero on target.
double velocity_tracking_reward(double velocity, double target);

// A step's reward towards target `target`, from the task's terms and the
// velocity measured over the step.
double velocity_goal_reward(const RewardTerms& terms, double velocity, double target);

}  // namespace uavbench::mujoco
