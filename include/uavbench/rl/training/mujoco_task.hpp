#pragma once

// A MuJoCo locomotion task behind the training loop's environment interface
// (rl/training/environment.hpp): MujocoEnvironment's observation as floats, its
// termination and time limit apart. Its velocity-goal form
// (mujoco/velocity_goal.hpp, docs/mujoco.md, "Velocity goals") is the
// goal-conditioned one: the target velocity v* is appended to the
// observation, a step achieves the forward velocity measured over it, and
// the reward is the task's with the forward term replaced by -|v - v*|.
// This file and its source are the one place rl meets MuJoCo's tasks.

#include <cstdint>
#include <string>
#include <vector>

#include "uavbench/mujoco/mujoco_environment.hpp"
#include "uavbench/mujoco/velocity_goal.hpp"
#include "uavbench/rl/training/environment.hpp"

namespace uavbench::rl {

class MujocoTask final : public Environment, public GoalEnvironment {
 public:
  // Info of a step: the forward velocity, the reward without its forward
  // term (healthy - control cost - contact cost), and the task's termination.
  static constexpr int kInfoVelocity = 0;
  static constexpr int kInfoGoalFreeReward = 1;
  static constexpr int kInfoTerminated = 2;

  // `velocity_goal`: the goal-conditioned form, with targets in the task's
  // velocity_goal_range().
  MujocoTask(const mujoco::LocomotionTask& task, int max_episode_steps, bool velocity_goal);

  mujoco::MujocoEnvironment& mujoco() { return environment_; }
  bool has_velocity_goal() const { return velocity_goal_; }
  const mujoco::VelocityGoalRange& goal_range() const { return goal_range_; }
  double target_velocity() const { return goal_; }

  // Environment
  int observation_size() const override { return task_observation_size_ + (velocity_goal_ ? 1 : 0); }
  int action_size() const override { return action_size_; }
  void reset(std::uint64_t seed, float* observation) override;
  EnvironmentStep step(const float* action, float* observation, double* info) override;
  std::vector<std::string> info_names() const override { return {"forward_velocity", "goal_free_reward", "terminated"}; }
  GoalEnvironment* goals() override { return velocity_goal_ ? this : nullptr; }
  const GoalEnvironment* goals() const override { return velocity_goal_ ? this : nullptr; }

  // GoalEnvironment (velocity goals)
  int goal_size() const override { return 1; }
  int state_size() const override { return task_observation_size_; }
  void observe(const double* state, const double* goal, float* observation) const override;
  void current_state(double* state) const override;
  void achieved_goal(double* goal) const override { goal[0] = last_velocity_; }
  void desired_goal(double* goal) const override { goal[0] = goal_; }
  // The target of the episode in flight and of those reset from now on.
  void set_desired_goal(const double* goal, float* observation) override;
  bool start_achieves_goal() const override { return false; }
  // A training episode's target: uniform over the range, the same on every standard library.
  bool draw_training_goal(std::uint64_t seed, double* goal) const override;
  // The evaluation's targets: `episodes` of them spread evenly over the range.
  std::vector<std::vector<double>> evaluation_goals(int episodes) const override;
  // The goal-free part first, then the tracking term: the order HER has
  // always summed a relabelled reward in (velocity_goal_reward() adds the
  // same terms in another order and may differ in the last bit).
  double compute_reward(const double* achieved, const double* desired, const double* info) const override;
  bool compute_terminated(const double*, const double*, const double* info) const override {
    return info[kInfoTerminated] != 0.0;
  }

 private:
  mujoco::MujocoEnvironment environment_;
  bool velocity_goal_;
  mujoco::VelocityGoalRange goal_range_;
  int task_observation_size_;
  int action_size_;
  double goal_ = 0.0;
  double last_velocity_ = 0.0;
  std::vector<double> task_observation_, action_;
};

}  // namespace uavbench::rl
