#include "uavbench/rl/velocity_relabeller.hpp"

#include <algorithm>

#include "uavbench/mujoco/velocity_goal.hpp"

namespace uavbench::rl {

VelocityGoalRelabeller::VelocityGoalRelabeller(HerStrategy strategy, int goals_per_transition, int action_size)
    : strategy_(strategy), goals_per_transition_(goals_per_transition), action_size_(action_size) {}

void VelocityGoalRelabeller::store_transition(const VelocityGoalEpisode& episode, int t, double goal,
                                              ReplayBuffer* buffer) {
  const int n = episode.observation_size;
  observation_.resize(static_cast<std::size_t>(n) + 1);
  next_observation_.resize(static_cast<std::size_t>(n) + 1);
  const float* s = episode.observations.data() + static_cast<std::size_t>(t) * n;
  std::copy(s, s + n, observation_.begin());
  std::copy(s + n, s + 2 * n, next_observation_.begin());
  observation_[n] = next_observation_[n] = static_cast<float>(goal);
  const double reward =
      episode.goal_free_rewards[t] + mujoco::velocity_tracking_reward(episode.velocities[t], goal);
  buffer->add(observation_.data(), episode.actions.data() + static_cast<std::size_t>(t) * action_size_,
              static_cast<float>(reward), next_observation_.data(), episode.terminals[t] != 0);
}

int VelocityGoalRelabeller::store(const VelocityGoalEpisode& episode, std::mt19937_64& rng, ReplayBuffer* buffer) {
  const int steps = episode.transitions();
  int stored = 0;
  for (int t = 0; t < steps; ++t) {
    store_transition(episode, t, episode.goal, buffer);
    ++stored;
    if (strategy_ == HerStrategy::kNone) continue;
    for (int k = 0; k < goals_per_transition_; ++k) {
      int source = steps - 1;  // final
      if (strategy_ == HerStrategy::kEpisode) source = std::uniform_int_distribution<int>(0, steps - 1)(rng);
      if (strategy_ == HerStrategy::kFuture) source = std::uniform_int_distribution<int>(t, steps - 1)(rng);
      store_transition(episode, t, episode.velocities[source], buffer);
      ++stored;
    }
  }
  return stored;
}

}  // namespace uavbench::rl
