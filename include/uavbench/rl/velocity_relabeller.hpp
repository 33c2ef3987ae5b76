#pragma once

// HER for the velocity-goal variant of a locomotion task
// (mujoco/velocity_goal.hpp): the achieved goal of a step is the forward
// velocity measured over it, and a relabelled step swaps only the tracking
// term of its reward; termination does not depend on the goal. The same
// strategies as the UAV scene's relabeller (hindsight_relabeller.hpp), so
// that SACHER is the paper's Algorithm 1 on either.

#include <random>
#include <vector>

#include "uavbench/rl/hindsight_relabeller.hpp"
#include "uavbench/rl/replay_buffer.hpp"

namespace uavbench::rl {

// One finished episode: the task's observations without the goal, and per
// step what relabelling needs.
struct VelocityGoalEpisode {
  int observation_size = 0;            // the task's, without the goal
  double goal = 0.0;                   // the target velocity it was flown with
  std::vector<float> observations;     // (T + 1) x observation_size, row after row
  std::vector<float> actions;          // T x action_size
  std::vector<double> velocities;      // T: the achieved goal of each step
  std::vector<double> goal_free_rewards;  // T: healthy - control cost - contact cost
  std::vector<char> terminals;         // T: the task ended the episode at this step
  int transitions() const { return static_cast<int>(velocities.size()); }
};

class VelocityGoalRelabeller {
 public:
  VelocityGoalRelabeller(HerStrategy strategy, int goals_per_transition, int action_size);

  // Stores every transition with the episode's goal, then m copies with
  // goals drawn by the strategy from the episode's velocities. Returns how
  // many were stored.
  int store(const VelocityGoalEpisode& episode, std::mt19937_64& rng, ReplayBuffer* buffer);

  HerStrategy strategy() const { return strategy_; }
  int goals_per_transition() const { return strategy_ == HerStrategy::kNone ? 0 : goals_per_transition_; }

 private:
  void store_transition(const VelocityGoalEpisode& episode, int t, double goal, ReplayBuffer* buffer);

  HerStrategy strategy_;
  int goals_per_transition_;
  int action_size_;
  std::vector<float> observation_, next_observation_;  // with the goal appended
};

}  // namespace uavbench::rl
