#include "uavbench/rl/training/policy_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/rl/nn/random.hpp"

namespace uavbench::rl {

namespace {

// |achieved - desired|; for one component its absolute value exactly.
double goal_distance(const std::vector<double>& achieved, const std::vector<double>& desired) {
  if (achieved.size() == 1) return std::abs(achieved[0] - desired[0]);
  double squares = 0.0;
  for (std::size_t i = 0; i < achieved.size(); ++i) squares += (achieved[i] - desired[i]) * (achieved[i] - desired[i]);
  return std::sqrt(squares);
}

}  // namespace

std::vector<std::vector<double>> spread_goals(double low, double high, int count) {
  std::vector<std::vector<double>> goals;
  for (int k = 0; k < count; ++k) goals.push_back({low + (high - low) * (k + 0.5) / count});
  return goals;
}

PolicyEvaluation evaluate_policy(Agent& agent, Environment& environment, const EvaluationPlan& plan) {
  if (plan.episodes < 1) throw InputError("an evaluation needs at least one episode, got " + std::to_string(plan.episodes));
  GoalEnvironment* goals = environment.goals();
  const bool planned_goals = !plan.goals.empty();
  if (planned_goals && (goals == nullptr || static_cast<int>(plan.goals.size()) != plan.episodes)) {
    throw std::logic_error("evaluate_policy: planned goals need an environment with goals and one goal per episode");
  }
  std::vector<float> observation(static_cast<std::size_t>(environment.observation_size()));
  std::vector<float> action(static_cast<std::size_t>(environment.action_size()));
  std::vector<double> info(static_cast<std::size_t>(environment.info_size()));
  std::vector<double> achieved(goals ? static_cast<std::size_t>(goals->goal_size()) : 0);
  PolicyEvaluation evaluation;
  double steps = 0.0, goal_error = 0.0;
  for (int k = 0; k < plan.episodes; ++k) {
    EvaluationEpisode episode;
    episode.index = k;
    environment.reset(derive_seed(plan.run_seed, RandomStream::kEvaluationEpisodes) + static_cast<std::uint64_t>(k),
                      observation.data());
    if (planned_goals) {
      episode.goal = plan.goals[static_cast<std::size_t>(k)];
      goals->set_desired_goal(episode.goal.data(), observation.data());
    }
    std::vector<double> info_sum(info.size(), 0.0);
    double episode_goal_error = 0.0;
    for (;;) {
      agent.act(observation.data(), /*deterministic=*/true, action.data());
      const EnvironmentStep step = environment.step(action.data(), observation.data(), info.data());
      episode.episode_return += step.reward;
      for (std::size_t i = 0; i < info.size(); ++i) info_sum[i] += info[i];
      if (planned_goals) {
        goals->achieved_goal(achieved.data());
        const double error = goal_distance(achieved, episode.goal);
        goal_error += error;
        episode_goal_error += error;
      }
      steps += 1.0;
      ++episode.steps;
      if (step.terminated || step.truncated) {
        episode.terminated = step.terminated;
        break;
      }
    }
    for (const double sum : info_sum) episode.mean_info.push_back(sum / episode.steps);
    if (planned_goals) episode.goal_error = episode_goal_error / episode.steps;
    evaluation.episodes.push_back(std::move(episode));
  }
  EvalRow& row = evaluation.row;
  const auto& episodes = evaluation.episodes;
  const double n = static_cast<double>(episodes.size());
  double sum = 0.0, squares = 0.0;
  row.min_return = episodes.front().episode_return;
  row.max_return = episodes.front().episode_return;
  for (const EvaluationEpisode& e : episodes) {
    sum += e.episode_return;
    row.min_return = std::min(row.min_return, e.episode_return);
    row.max_return = std::max(row.max_return, e.episode_return);
  }
  row.episode_return = sum / n;
  for (const EvaluationEpisode& e : episodes) {
    squares += (e.episode_return - row.episode_return) * (e.episode_return - row.episode_return);
  }
  row.std_return = std::sqrt(squares / n);
  row.mean_steps = steps / n;
  if (planned_goals) row.velocity_error = goal_error / steps;
  return evaluation;
}

}  // namespace uavbench::rl
