#pragma once

#include <random>
#include <string>
#include <vector>

#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/observation_normalizer.hpp"
#include "uavbench/rl/replay_buffer.hpp"

namespace uavbench::rl {

// Where hindsight goals come from (Andrychowicz et al. 2017, Sec. 4.5):
//   episode  uniformly from all visited states s_0..s_T (the paper's, Alg. 1)
//   future   uniformly from the states after the transition, s_{t+1}..s_T
//   final    the last state s_T
//   none     no relabelling: plain experience replay
enum class HerStrategy { kNone, kEpisode, kFuture, kFinal };

std::string to_string(HerStrategy strategy);
HerStrategy parse_her_strategy(const std::string& name);  // throws InputError

// One finished episode as the environment flew it: T + 1 states, T actions
// (normalised to [-1, 1]), and the goal it was flown towards.
struct EpisodeRecord {
  Goal goal;
  std::vector<UavState> states;
  std::vector<float> actions;
  int transitions() const { return static_cast<int>(actions.size()); }
};

// Stores an episode in the replay buffer, HER-style: every transition with
// the episode's goal, then `goals_per_transition` (m) copies with goals g'
// drawn by the strategy from the (x, y) of visited states. Reward and done
// are recomputed for each goal through the environment's pure functions,
// r(s_{t+1}, g') and done(s_{t+1}, g'), so a relabelled transition is scored
// exactly as the environment would have scored it. The agent never sees
// this: HER is a replay-side concern, usable by any off-policy agent.
//
// Ours, off at 0: `goal_jitter` J moves each relabelled goal by a uniform
// offset in [-J, J]² from the visited state it was drawn from. Goals on the
// flown path only ever teach "land where you are going"; a goal beside it
// shows the critic flights that pass a square by centimetres, and which
// turn would have landed (docs/learners.md, "Goal jitter").
class HindsightRelabeller {
 public:
  HindsightRelabeller(HerStrategy strategy, int goals_per_transition, const UavEnvironment& environment,
                      const ObservationNormalizer& normalizer, double goal_jitter = 0.0);

  // Returns how many transitions were stored: T (1 + m), or T without HER.
  int store(const EpisodeRecord& episode, std::mt19937_64& rng, ReplayBuffer* buffer) const;

  HerStrategy strategy() const { return strategy_; }
  int goals_per_transition() const { return goals_per_transition_; }

 private:
  void store_transition(const EpisodeRecord& episode, int t, const Goal& goal, ReplayBuffer* buffer) const;

  HerStrategy strategy_;
  int goals_per_transition_;
  double goal_jitter_;
  const UavEnvironment& environment_;
  ObservationNormalizer normalizer_;
};

}  // namespace uavbench::rl
