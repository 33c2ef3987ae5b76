#include "uavbench/rl/hindsight_relabeller.hpp"

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

std::string to_string(HerStrategy strategy) {
  switch (strategy) {
    case HerStrategy::kNone: return "none";
    case HerStrategy::kEpisode: return "episode";
    case HerStrategy::kFuture: return "future";
    case HerStrategy::kFinal: return "final";
  }
  return "none";
}

HerStrategy parse_her_strategy(const std::string& name) {
  if (name == "none") return HerStrategy::kNone;
  if (name == "episode") return HerStrategy::kEpisode;
  if (name == "future") return HerStrategy::kFuture;
  if (name == "final") return HerStrategy::kFinal;
  throw InputError("unknown HER strategy '" + name + "' (expected none, episode, future or final)");
}

HindsightRelabeller::HindsightRelabeller(HerStrategy strategy, int goals_per_transition,
                                         const UavEnvironment& environment, const ObservationNormalizer& normalizer,
                                         double goal_jitter)
    : strategy_(strategy),
      goals_per_transition_(strategy == HerStrategy::kNone ? 0 : goals_per_transition),
      goal_jitter_(goal_jitter),
      environment_(environment),
      normalizer_(normalizer) {}

void HindsightRelabeller::store_transition(const EpisodeRecord& episode, int t, const Goal& goal,
                                           ReplayBuffer* buffer) const {
  const UavState& state = episode.states[t];
  const UavState& next_state = episode.states[t + 1];
  float observation[ObservationNormalizer::kMaxSize];
  float next_observation[ObservationNormalizer::kMaxSize];
  normalizer_.apply(make_observation(state, goal), observation);
  normalizer_.apply(make_observation(next_state, goal), next_observation);
  // The transition carries r(s_{t+1}, g) and done(s_{t+1}, g) (docs/scene.md,
  // "Dynamics, reward, termination").
  const float reward = static_cast<float>(environment_.reward(next_state, goal));
  const bool done = environment_.done(next_state, goal);
  buffer->add(observation, &episode.actions[t], reward, next_observation, done);
}

int HindsightRelabeller::store(const EpisodeRecord& episode, std::mt19937_64& rng, ReplayBuffer* buffer) const {
  const int T = episode.transitions();
  if (static_cast<int>(episode.states.size()) != T + 1) {
    throw std::logic_error("HindsightRelabeller: an episode needs one more state than actions");
  }
  int stored = 0;
  for (int t = 0; t < T; ++t) {
    // Standard experience replay: the goal the episode was flown towards.
    store_transition(episode, t, episode.goal, buffer);
    ++stored;
    // Hindsight: m further goals g' = (x, y) of a visited state.
    for (int k = 0; k < goals_per_transition_; ++k) {
      int index = T;  // final
      if (strategy_ == HerStrategy::kEpisode) {
        index = std::uniform_int_distribution<int>(0, T)(rng);
      } else if (strategy_ == HerStrategy::kFuture) {
        index = std::uniform_int_distribution<int>(t + 1, T)(rng);
      }
      const UavState& achieved = episode.states[index];
      Goal goal{achieved.x, achieved.y};
      if (goal_jitter_ > 0.0) {  // no draw at 0: runs without it stay bit for bit what they were
        std::uniform_real_distribution<double> offset(-goal_jitter_, goal_jitter_);
        goal.x += offset(rng);
        goal.y += offset(rng);
      }
      store_transition(episode, t, goal, buffer);
      ++stored;
    }
  }
  return stored;
}

}  // namespace uavbench::rl
