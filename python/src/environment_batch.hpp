#pragma once

// N copies of the UAV environment (env/uav_environment.hpp) stepped by one
// call on flat arrays: what uavbench.VectorEnv and, with N = 1,
// uavbench.make's environment step (docs/python.md, "Vector environment").
//
// Per copy the observation is [x, y, z, psi, psi_dot, gx, gy] (the paper's
// merged state and goal, unnormalised) and the action the yaw torque,
// clipped to the scene's bounds. A step reaches s_{t+1} with the reward
// r(s_{t+1}, g); `terminated` is the scene's done(s_{t+1}) (landing, the
// ground, a collision where the scene ends on one); `truncated` is the
// optional step limit (the paper's episodes have none: z is a clock).
//
// Auto-reset (Gymnasium 0.29's vector semantics): a copy whose episode ends
// is reset within the same step; its outputs then carry the next episode's
// first observation, and `final_observations` the one it ended in. Copy i's episodes
// are seeded seed + i, seed + i + N, seed + i + 2N, ... from the seed of
// the last reset_all.

#include <cstdint>
#include <vector>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_environment.hpp"

namespace uavbench::python {

inline constexpr int kStateSize = static_cast<int>(UavState::kSize);
inline constexpr int kGoalSize = static_cast<int>(Goal::kSize);
inline constexpr int kObservationValues = static_cast<int>(kObservationSize);

// Where one step writes, each array holding size() rows.
struct BatchStepOutput {
  double* observations = nullptr;  // [N, 7]: s_{t+1} and g, or the next episode's start
  double* final_observations = nullptr;  // [N, 7]: s_{t+1} and g, before any auto-reset
  double* rewards = nullptr;       // [N]
  bool* terminated = nullptr;      // [N]
  bool* truncated = nullptr;       // [N]
  bool* success = nullptr;         // [N]: s_{t+1} is in the landing square
  bool* collision = nullptr;       // [N]: s_{t+1} touches an obstacle (FCL)
  double* start_rewards = nullptr; // [N]: r(s_0, g) of an episode auto-reset in this step, else 0
  std::uint64_t* seeds = nullptr;  // [N]: the seed of the episode each copy is in after the step
};

class EnvironmentBatch {
 public:
  // `max_episode_steps` 0: no limit.
  EnvironmentBatch(const Scene& scene, int count, int max_episode_steps, bool auto_reset);

  int size() const { return static_cast<int>(environments_.size()); }
  const Scene& scene() const { return environments_.front().scene(); }
  int max_episode_steps() const { return max_episode_steps_; }
  bool auto_reset() const { return auto_reset_; }

  // Every copy: copy i starts the episode of seed + i.
  void reset_all(std::uint64_t seed, double* observations, double* start_rewards);
  // One copy, with a seed of its own, or at a given start and goal.
  void reset_one(int index, std::uint64_t seed, double* observation, double* start_reward);
  void reset_one_to(int index, const UavState& start, const Goal& goal, double* observation, double* start_reward);

  // `torques` holds size() values. InputError for a non-finite torque, a
  // copy not reset yet, or (without auto-reset) one whose episode ended.
  void step(const double* torques, const BatchStepOutput& out);

  const UavEnvironment& environment(int index) const { return environments_.at(static_cast<std::size_t>(index)); }
  std::uint64_t episode_seed(int index) const { return seeds_.at(static_cast<std::size_t>(index)); }

  // The reward and termination had the state `states[i]` been reached
  // towards `desired_goals[i]` (GoalEnv's compute_reward /
  // compute_terminated), for `count` rows.
  void compute_rewards(int count, const double* desired_goals, const double* states, double* rewards) const;
  void compute_terminated(int count, const double* desired_goals, const double* states, bool* terminated) const;

 private:
  enum class Phase { kNotReset, kRunning, kEnded };
  void start(int index, double* observation, double* start_reward);

  std::vector<UavEnvironment> environments_;
  std::vector<Phase> phases_;
  std::vector<std::uint64_t> seeds_;
  int max_episode_steps_ = 0;
  bool auto_reset_ = false;
};

// Writes [s, g] into `out` (7 values).
void write_observation(const UavState& state, const Goal& goal, double* out);
UavState state_from(const double* values);

}  // namespace uavbench::python
