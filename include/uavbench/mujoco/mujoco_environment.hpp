#pragma once

// A locomotion task as an environment: one MuJoCo model and its data,
// stepped `frame_skip` physics steps per action, reset with the task's noise
// from a seed, truncated after `max_episode_steps` control steps
// (Gymnasium's TimeLimit: 1000). Actions are in [-1, 1]^action_size() and
// are mapped linearly onto each actuator's control range.

#include <cstdint>
#include <memory>
#include <random>

#include "uavbench/mujoco/locomotion_task.hpp"

namespace uavbench::mujoco {

struct LocomotionStep {
  RewardTerms terms;
  double reward = 0.0;            // terms.total()
  double forward_velocity = 0.0;  // (forward position after - before) / control_timestep()
  bool terminated = false;        // the task's termination: a terminal for the critic
  bool truncated = false;         // the time limit: bootstrapped, not a terminal
};

class MujocoEnvironment {
 public:
  // Compiles the task's model; a model that does not compile, or has an
  // actuator without a control range, is a std::runtime_error with MuJoCo's
  // message on one line. max_episode_steps must be > 0 (InputError).
  explicit MujocoEnvironment(const LocomotionTask& task, int max_episode_steps = 1000);
  ~MujocoEnvironment();
  MujocoEnvironment(const MujocoEnvironment&) = delete;
  MujocoEnvironment& operator=(const MujocoEnvironment&) = delete;

  const LocomotionTask& task() const { return task_; }
  int observation_size() const;
  int action_size() const;          // the model's actuators
  double control_timestep() const;  // frame_skip * the model's timestep
  int max_episode_steps() const { return max_episode_steps_; }
  int steps() const { return steps_; }  // control steps since the last reset

  // A new episode whose reset noise is drawn from std::mt19937_64(seed):
  // the same seed gives the same episode to the bit.
  void reset(std::uint64_t seed, double* observation);

  // One control step; `action` is clipped to [-1, 1] first (a non-finite
  // value is an InputError). Stepping an episode that has ended, or before
  // the first reset, is a logic error (std::logic_error).
  LocomotionStep step(const double* action, double* observation);

  // Puts the episode in progress into this state (model().nq positions,
  // model().nv velocities) and recomputes what follows from it
  // (mj_forward), as Gymnasium's set_state does; the step count and the
  // controls stay. For tests and chosen starts; without an episode in
  // progress it is a logic error.
  void set_state(const double* qpos, const double* qvel, double* observation);

  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }

 private:
  const LocomotionTask& task_;
  int max_episode_steps_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::mt19937_64 random_;
  int steps_ = 0;
  bool ended_ = true;
};

}  // namespace uavbench::mujoco
