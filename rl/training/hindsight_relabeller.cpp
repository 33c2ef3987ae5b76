#include "uavbench/rl/training/hindsight_relabeller.hpp"

#include <stdexcept>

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

GoalEpisode GoalEpisode::start(const Environment& environment) {
  const GoalEnvironment* goals = environment.goals();
  if (!goals) throw std::logic_error("GoalEpisode: the environment has no goals");
  GoalEpisode episode;
  episode.state_size = goals->state_size();
  episode.goal_size = goals->goal_size();
  episode.action_size = environment.action_size();
  episode.info_size = environment.info_size();
  episode.desired_goal.resize(static_cast<std::size_t>(episode.goal_size));
  goals->desired_goal(episode.desired_goal.data());
  episode.states.resize(static_cast<std::size_t>(episode.state_size));
  goals->current_state(episode.states.data());
  if (goals->start_achieves_goal()) {
    episode.achieved_goals.resize(static_cast<std::size_t>(episode.goal_size));
    goals->achieved_goal(episode.achieved_goals.data());
  }
  return episode;
}

void GoalEpisode::add_step(const Environment& environment, const float* action, const double* info) {
  const GoalEnvironment& goals = *environment.goals();
  states.resize(states.size() + static_cast<std::size_t>(state_size));
  goals.current_state(states.data() + states.size() - state_size);
  achieved_goals.resize(achieved_goals.size() + static_cast<std::size_t>(goal_size));
  goals.achieved_goal(achieved_goals.data() + achieved_goals.size() - goal_size);
  actions.insert(actions.end(), action, action + action_size);
  infos.insert(infos.end(), info, info + info_size);
}

HindsightRelabeller::HindsightRelabeller(HerStrategy strategy, int goals_per_transition,
                                         const GoalEnvironment& environment, double goal_jitter)
    : strategy_(strategy),
      goals_per_transition_(strategy == HerStrategy::kNone ? 0 : goals_per_transition),
      goal_jitter_(goal_jitter),
      environment_(environment) {}

void HindsightRelabeller::store_transition(const GoalEpisode& episode, int t, const double* goal,
                                           ReplayBuffer* buffer) {
  const int first_achieved = environment_.start_achieves_goal() ? 0 : 1;  // state of achieved_goals[0]
  const double* state = episode.states.data() + static_cast<std::size_t>(t) * episode.state_size;
  const double* achieved = episode.achieved_goals.data() + static_cast<std::size_t>(t + 1 - first_achieved) * episode.goal_size;
  const double* info = episode.infos.data() + static_cast<std::size_t>(t) * episode.info_size;
  environment_.observe(state, goal, observation_.data());
  environment_.observe(state + episode.state_size, goal, next_observation_.data());
  // The transition carries the reward and termination of the state it
  // reached (docs/scene.md, "Dynamics, reward, termination").
  const float reward = static_cast<float>(environment_.compute_reward(achieved, goal, info));
  const bool done = environment_.compute_terminated(achieved, goal, info);
  buffer->add(observation_.data(), episode.actions.data() + static_cast<std::size_t>(t) * episode.action_size, reward,
              next_observation_.data(), done);
}

int HindsightRelabeller::store(const GoalEpisode& episode, std::mt19937_64& rng, ReplayBuffer* buffer) {
  const int T = episode.transitions();
  const int first_achieved = environment_.start_achieves_goal() ? 0 : 1;
  const int achieved_count = episode.goal_size > 0 ? static_cast<int>(episode.achieved_goals.size()) / episode.goal_size : 0;
  if (static_cast<int>(episode.states.size()) != (T + 1) * episode.state_size || achieved_count != T + 1 - first_achieved) {
    throw std::logic_error("HindsightRelabeller: an episode needs one more state than actions, and a goal per state");
  }
  observation_.resize(static_cast<std::size_t>(buffer->observation_size()));
  next_observation_.resize(observation_.size());
  goal_.resize(static_cast<std::size_t>(episode.goal_size));
  const int last = achieved_count - 1;
  int stored = 0;
  for (int t = 0; t < T; ++t) {
    // Standard experience replay: the goal the episode was flown towards.
    store_transition(episode, t, episode.desired_goal.data(), buffer);
    ++stored;
    // Hindsight: m further goals g', each one the episode achieved.
    for (int k = 0; k < goals_per_transition_; ++k) {
      int index = last;  // final
      if (strategy_ == HerStrategy::kEpisode) {
        index = std::uniform_int_distribution<int>(0, last)(rng);
      } else if (strategy_ == HerStrategy::kFuture) {
        index = std::uniform_int_distribution<int>(t + 1 - first_achieved, last)(rng);  // reached after s_t
      }
      const double* achieved = episode.achieved_goals.data() + static_cast<std::size_t>(index) * episode.goal_size;
      goal_.assign(achieved, achieved + episode.goal_size);
      if (goal_jitter_ > 0.0) {  // no draw at 0: runs without it stay bit for bit what they were
        std::uniform_real_distribution<double> offset(-goal_jitter_, goal_jitter_);
        for (double& component : goal_) component += offset(rng);
      }
      store_transition(episode, t, goal_.data(), buffer);
      ++stored;
    }
  }
  return stored;
}

}  // namespace uavbench::rl
