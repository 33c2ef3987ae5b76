#include "uavbench/rl/locomotion_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/rl/random.hpp"

namespace uavbench::rl {

double evaluation_goal(const LocomotionEvalPlan& plan, int k) {
  return plan.goal_range.low + (plan.goal_range.high - plan.goal_range.low) * (k + 0.5) / plan.episodes;
}

LocomotionEvaluation evaluate_locomotion(Agent& agent, MujocoTask& task, const LocomotionEvalPlan& plan) {
  if (plan.episodes < 1) throw InputError("an evaluation needs at least one episode, got " + std::to_string(plan.episodes));
  if (plan.velocity_goal != task.has_velocity_goal()) {
    throw std::logic_error("evaluate_locomotion: the plan and the task disagree on velocity goals");
  }
  std::vector<float> observation(static_cast<std::size_t>(task.observation_size()));
  std::vector<float> action(static_cast<std::size_t>(task.action_size()));
  std::vector<double> info(static_cast<std::size_t>(task.info_size()));
  LocomotionEvaluation evaluation;
  // The row's velocity error is over every step of every episode, summed in
  // flight order, so that evals.csv does not change with this refactoring.
  double steps = 0.0, velocity_error = 0.0;
  for (int k = 0; k < plan.episodes; ++k) {
    LocomotionEvalEpisode episode;
    episode.index = k;
    episode.goal = plan.velocity_goal ? evaluation_goal(plan, k) : 0.0;
    task.set_target_velocity(episode.goal);
    task.reset(derive_seed(plan.run_seed, RandomStream::kEvaluationEpisodes) + static_cast<std::uint64_t>(k),
               observation.data());
    double velocity_sum = 0.0, episode_velocity_error = 0.0;
    for (;;) {
      agent.act(observation.data(), /*deterministic=*/true, action.data());
      const EnvironmentStep step = task.step(action.data(), observation.data(), info.data());
      const double velocity = info[MujocoTask::kInfoVelocity];
      episode.episode_return += step.reward;
      const double error = std::abs(velocity - episode.goal);
      velocity_error += error;
      episode_velocity_error += error;
      velocity_sum += velocity;
      steps += 1.0;
      ++episode.steps;
      if (step.terminated || step.truncated) {
        episode.terminated = step.terminated;
        break;
      }
    }
    episode.mean_velocity = velocity_sum / episode.steps;
    if (plan.velocity_goal) episode.velocity_error = episode_velocity_error / episode.steps;
    evaluation.episodes.push_back(episode);
  }
  LocomotionEvalRow& row = evaluation.row;
  const auto& episodes = evaluation.episodes;
  const double n = static_cast<double>(episodes.size());
  double sum = 0.0, squares = 0.0;
  row.min_return = episodes.front().episode_return;
  row.max_return = episodes.front().episode_return;
  for (const LocomotionEvalEpisode& e : episodes) {
    sum += e.episode_return;
    row.min_return = std::min(row.min_return, e.episode_return);
    row.max_return = std::max(row.max_return, e.episode_return);
  }
  row.mean_return = sum / n;
  for (const LocomotionEvalEpisode& e : episodes) squares += (e.episode_return - row.mean_return) * (e.episode_return - row.mean_return);
  row.std_return = std::sqrt(squares / n);
  row.mean_steps = steps / n;
  if (plan.velocity_goal) row.velocity_error = velocity_error / steps;
  return evaluation;
}

std::string locomotion_eval_episodes_csv(const std::vector<LocomotionEvalEpisode>& episodes, bool velocity_goal) {
  std::string text = std::string("episode,") + (velocity_goal ? "goal," : "") +
                     "episode_return,steps,terminated,mean_velocity" + (velocity_goal ? ",velocity_error" : "") + "\n";
  for (const LocomotionEvalEpisode& e : episodes) {
    text += std::to_string(e.index) + ',';
    if (velocity_goal) text += format_double(e.goal) + ',';
    text += format_double(e.episode_return) + ',' + std::to_string(e.steps) + ',' + (e.terminated ? "1" : "0") + ',' +
            format_double(e.mean_velocity);
    if (velocity_goal) text += ',' + format_double(e.velocity_error);
    text += '\n';
  }
  return text;
}

}  // namespace uavbench::rl
