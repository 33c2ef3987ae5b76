#pragma once

// Hindsight experience replay (Andrychowicz et al. 2017) as a replay-side
// concern, the way SB3's HerReplayBuffer does it: the relabeller stores a
// finished episode through the task's GoalEnvironment (environment.hpp),
// whose compute_reward() and compute_terminated() score every relabelled
// transition exactly as the task would have. It never knows the task, and
// the agent never sees it: usable by any off-policy agent on any task with
// goals (the UAV scene, MuJoCo's velocity goals).

#include <random>
#include <string>
#include <vector>

#include "uavbench/rl/training/environment.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"

namespace uavbench::rl {

// Where hindsight goals come from (Andrychowicz et al. 2017, Sec. 4.5):
//   episode  uniformly from every goal the episode achieved
//   future   uniformly from the goals achieved after the transition
//   final    the last achieved goal
//   none     no relabelling: plain experience replay
// On a task whose start achieves a goal (the UAV's position) the episode's
// achieved goals are those of s_0..s_T (the paper's Algorithm 1), on one
// whose goal is measured over a step (a velocity) those of s_1..s_T.
enum class HerStrategy { kNone, kEpisode, kFuture, kFinal };

std::string to_string(HerStrategy strategy);
HerStrategy parse_her_strategy(const std::string& name);  // throws InputError

// One finished episode as relabelling needs it: T + 1 goal-free states
// (GoalEnvironment::state_size()), T actions in the agent's [-1, 1], the
// goals achieved (T + 1 or T, see above), the T steps' info
// (Environment::info_names()) and the goal it was flown towards.
struct GoalEpisode {
  int state_size = 0, goal_size = 0, action_size = 0, info_size = 0;
  std::vector<double> desired_goal;
  std::vector<double> states;
  std::vector<float> actions;
  std::vector<double> achieved_goals;
  std::vector<double> infos;

  // An empty episode with `environment`'s sizes and the state and goal
  // the environment was just reset to.
  static GoalEpisode start(const Environment& environment);
  // Appends the step the environment just took with `action` and `info`.
  void add_step(const Environment& environment, const float* action, const double* info);
  int transitions() const { return action_size > 0 ? static_cast<int>(actions.size()) / action_size : 0; }
};

// Stores an episode in the replay buffer, HER-style: every transition with
// the episode's goal, then `goals_per_transition` (m) copies with goals g'
// drawn by the strategy from the goals it achieved.
//
// Ours, off at 0: `goal_jitter` J moves each relabelled goal by a uniform
// offset in [-J, J] in each of its components. On the UAV scene goals on the
// flown path only ever teach "land where you are going"; a goal beside it
// shows the critic flights that pass a square by centimetres, and which
// turn would have landed (docs/learners.md, "Goal jitter").
class HindsightRelabeller {
 public:
  HindsightRelabeller(HerStrategy strategy, int goals_per_transition, const GoalEnvironment& environment,
                      double goal_jitter = 0.0);

  // Returns how many transitions were stored: T (1 + m), or T without HER.
  int store(const GoalEpisode& episode, std::mt19937_64& rng, ReplayBuffer* buffer);

  HerStrategy strategy() const { return strategy_; }
  int goals_per_transition() const { return goals_per_transition_; }

 private:
  void store_transition(const GoalEpisode& episode, int t, const double* goal, ReplayBuffer* buffer);

  HerStrategy strategy_;
  int goals_per_transition_;
  double goal_jitter_;
  const GoalEnvironment& environment_;
  std::vector<float> observation_, next_observation_;
  std::vector<double> goal_;
};

}  // namespace uavbench::rl
