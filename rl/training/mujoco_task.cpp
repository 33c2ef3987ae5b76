#include "uavbench/rl/training/mujoco_task.hpp"

#include <algorithm>
#include <memory>
#include <random>

#include "uavbench/mujoco/portable_random.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"
#include "uavbench/rl/training/policy_evaluation.hpp"

namespace uavbench::rl {

MujocoTask::MujocoTask(const mujoco::LocomotionTask& task, int max_episode_steps, bool velocity_goal)
    : environment_(task, max_episode_steps),
      velocity_goal_(velocity_goal),
      goal_range_(velocity_goal ? mujoco::velocity_goal_range(task.name()) : mujoco::VelocityGoalRange{}),
      task_observation_size_(environment_.observation_size()),
      action_size_(environment_.action_size()),
      task_observation_(static_cast<std::size_t>(task_observation_size_)),
      action_(static_cast<std::size_t>(action_size_)) {}

void MujocoTask::reset(std::uint64_t seed, float* observation) {
  environment_.reset(seed, task_observation_.data());
  last_velocity_ = 0.0;
  observe(task_observation_.data(), &goal_, observation);
}

EnvironmentStep MujocoTask::step(const float* action, float* observation, double* info) {
  std::copy(action, action + action_size_, action_.begin());
  const mujoco::LocomotionStep step = environment_.step(action_.data(), task_observation_.data());
  last_velocity_ = step.forward_velocity;
  observe(task_observation_.data(), &goal_, observation);
  info[kInfoVelocity] = step.forward_velocity;
  info[kInfoGoalFreeReward] = step.terms.healthy - step.terms.control_cost - step.terms.contact_cost;
  info[kInfoTerminated] = step.terminated ? 1.0 : 0.0;
  const double reward =
      velocity_goal_ ? mujoco::velocity_goal_reward(step.terms, step.forward_velocity, goal_) : step.reward;
  return {reward, step.terminated, step.truncated};
}

void MujocoTask::set_desired_goal(const double* goal, float* observation) {
  goal_ = goal[0];
  observe(task_observation_.data(), &goal_, observation);
}

bool MujocoTask::draw_training_goal(std::uint64_t seed, double* goal) const {
  std::mt19937_64 generator(seed);
  goal[0] = mujoco::uniform_draw(generator, goal_range_.low, goal_range_.high);
  return true;
}

std::vector<std::vector<double>> MujocoTask::evaluation_goals(int episodes) const {
  return spread_goals(goal_range_.low, goal_range_.high, episodes);
}

void MujocoTask::observe(const double* state, const double* goal, float* observation) const {
  for (int i = 0; i < task_observation_size_; ++i) observation[i] = static_cast<float>(state[i]);
  if (velocity_goal_) observation[task_observation_size_] = static_cast<float>(goal[0]);
}

void MujocoTask::current_state(double* state) const {
  std::copy(task_observation_.begin(), task_observation_.end(), state);
}

double MujocoTask::compute_reward(const double* achieved, const double* desired, const double* info) const {
  return info[kInfoGoalFreeReward] + mujoco::velocity_tracking_reward(achieved[0], desired[0]);
}

}  // namespace uavbench::rl

// --- The MuJoCo tasks' registry entry (environment_registry.hpp) -----------

namespace uavbench::rl {

EnvironmentEntry mujoco_environment_entry() {
  EnvironmentEntry entry;
  entry.prefix = "mujoco:";
  entry.kind = "mujoco";
  entry.summary = "MuJoCo locomotion tasks after Gymnasium's -v4: mujoco:TASK, mujoco:TASK-velocity (docs/mujoco.md)";
  entry.make = [](const std::string& scene, const SettingList& settings) -> std::unique_ptr<Environment> {
    const LocomotionScene parsed = parse_locomotion_scene(scene);
    return std::make_unique<MujocoTask>(mujoco::find_locomotion_task(parsed.task), known_loop_settings<TrainerConfig>(settings, LoopDefaults::Unit::kStep).max_episode_steps,
                                        parsed.velocity_goal);
  };
  entry.capabilities = {/*goal_conditioned=*/true, /*flyable_scene=*/false};
  entry.loop = {LoopDefaults::Unit::kStep, LoopDefaults::Unit::kStep};
  entry.scene_has_goals = [](const std::string& scene) { return parse_locomotion_scene(scene).velocity_goal; };
  return entry;
}

}  // namespace uavbench::rl
