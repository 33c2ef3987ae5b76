#pragma once

// The deterministic evaluation of a policy on any environment behind the
// training loop's interface (environment.hpp): what the step-budget loop
// runs every eval_every_steps over eval_episodes episodes, and what
// `uavbench eval --policy DIR` runs on a trained MuJoCo policy, from the
// same starts, so that a saved policy's evaluation can be checked and
// looked into episode by episode (docs/mujoco.md, "Evaluating a trained
// policy"). The UAV scene's evaluation is one flight from the scene's
// start that is also an answer (a Path): policy_rollout.hpp.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/training/environment.hpp"
#include "uavbench/rl/training/training_log.hpp"

namespace uavbench::rl {

// Which episodes to fly: episode k resets from the seed
// derive_seed(run_seed, kEvaluationEpisodes) + k, the same at every
// evaluation of a run, so that evaluations differ by the policy only.
struct EvaluationPlan {
  std::uint64_t run_seed = 0;
  int episodes = 10;
  // Episode k's desired goal (GoalEnvironment::goal_size() values each),
  // set after its reset; empty: the episodes keep the goals their resets
  // give. Only for an environment with goals.
  std::vector<std::vector<double>> goals;
};

struct EvaluationEpisode {
  int index = 0;  // k, from 0
  std::vector<double> goal;  // its desired goal, as the plan gave it (empty without)
  double episode_return = 0.0;
  int steps = 0;
  bool terminated = false;  // ended by the task, not by the time limit
  // Each info value (Environment::info_names()) averaged over the episode's steps.
  std::vector<double> mean_info;
  // With planned goals: the distance from the achieved to the desired goal,
  // averaged over the episode's steps; NaN without.
  double goal_error = std::numeric_limits<double>::quiet_NaN();
};

struct PolicyEvaluation {
  std::vector<EvaluationEpisode> episodes;
  // Returns and steps over the episodes (velocity_error: the goal error over
  // every step of every episode, summed in flight order; NaN without
  // planned goals): the evals.csv row, but for env_steps and episode (the loop's).
  EvalRow row;
};

// Flies plan.episodes deterministic episodes of `agent` on `environment`,
// every one from a reset. InputError for fewer than one episode.
PolicyEvaluation evaluate_policy(Agent& agent, Environment& environment, const EvaluationPlan& plan);

// `count` goals of one component spread evenly over [low, high]: episode k's
// is low + (high - low)(k + 1/2)/count.
std::vector<std::vector<double>> spread_goals(double low, double high, int count);

}  // namespace uavbench::rl
