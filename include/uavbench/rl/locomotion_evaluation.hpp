#pragma once

// The deterministic evaluation of a policy on a MuJoCo task: what the
// training loop (locomotion_trainer.hpp) runs every eval_every_steps, and
// what `uavbench eval --policy DIR` runs on a trained policy, from the same
// starts, so that a saved policy's evaluation can be checked and looked
// into episode by episode (docs/mujoco.md, "Evaluating a trained policy").

#include <cstdint>
#include <string>
#include <vector>

#include "uavbench/mujoco/velocity_goal.hpp"
#include "uavbench/rl/agent.hpp"
#include "uavbench/rl/training_log.hpp"
#include "uavbench/rl/mujoco_task.hpp"

namespace uavbench::rl {

// Which episodes to fly: episode k resets from the reset noise of
// derive_seed(run_seed, kEvaluationEpisodes) + k, the same at every
// evaluation of a run, so that evaluations differ by the policy only.
struct LocomotionEvalPlan {
  std::uint64_t run_seed = 0;
  int episodes = 10;
  bool velocity_goal = false;
  mujoco::VelocityGoalRange goal_range;  // velocity goals only
};

// Episode k's target velocity: the range spread evenly over the episodes.
double evaluation_goal(const LocomotionEvalPlan& plan, int k);

struct LocomotionEvalEpisode {
  int index = 0;                // k, from 0
  double goal = 0.0;            // target velocity (velocity goals), 0 without
  double episode_return = 0.0;  // the task's reward, or the velocity-goal reward
  int steps = 0;
  bool terminated = false;      // ended by the task (fallen), not by the time limit
  double mean_velocity = 0.0;   // forward velocity averaged over the episode
  double velocity_error = 0.0;  // |v - v*| averaged over the episode (velocity goals), 0 without
};

struct LocomotionEvaluation {
  std::vector<LocomotionEvalEpisode> episodes;
  LocomotionEvalRow row;  // the evals.csv row, but for env_steps and episode (the caller's)
};

// Flies plan.episodes deterministic episodes of `agent` on `task` (its
// own: every episode starts with a reset; plan.velocity_goal must be the
// task's).
LocomotionEvaluation evaluate_locomotion(Agent& agent, MujocoTask& task, const LocomotionEvalPlan& plan);

// episodes.csv of `uavbench eval` on a MuJoCo task: one row per episode;
// goal and velocity_error only with velocity goals.
std::string locomotion_eval_episodes_csv(const std::vector<LocomotionEvalEpisode>& episodes, bool velocity_goal);

}  // namespace uavbench::rl
