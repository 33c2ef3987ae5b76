#include "uavbench/rl/locomotion_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/rl/random.hpp"

namespace uavbench::rl {

double evaluation_goal(const LocomotionEvalPlan& plan, int k) {
  return plan.goal_range.low + (plan.goal_range.high - plan.goal_range.low) * (k + 0.5) / plan.episodes;
}

void to_agent_observation(const std::vector<double>& task_observation, bool velocity_goal, double target, float* out) {
  for (std::size_t i = 0; i < task_observation.size(); ++i) out[i] = static_cast<float>(task_observation[i]);
  if (velocity_goal) out[task_observation.size()] = static_cast<float>(target);
}

LocomotionEvaluation evaluate_locomotion(Agent& agent, mujoco::MujocoEnvironment& environment,
                                         const LocomotionEvalPlan& plan) {
  if (plan.episodes < 1) throw InputError("an evaluation needs at least one episode, got " + std::to_string(plan.episodes));
  const int action_size = environment.action_size();
  std::vector<double> task_observation(environment.observation_size()), action(action_size);
  std::vector<float> observation(task_observation.size() + (plan.velocity_goal ? 1 : 0)), action_float(action_size);
  LocomotionEvaluation evaluation;
  // The row's velocity error is over every step of every episode, summed in
  // flight order, so that evals.csv does not change with this refactoring.
  double steps = 0.0, velocity_error = 0.0;
  for (int k = 0; k < plan.episodes; ++k) {
    environment.reset(derive_seed(plan.run_seed, RandomStream::kEvaluationEpisodes) + static_cast<std::uint64_t>(k),
                      task_observation.data());
    LocomotionEvalEpisode episode;
    episode.index = k;
    episode.goal = plan.velocity_goal ? evaluation_goal(plan, k) : 0.0;
    double velocity_sum = 0.0, episode_velocity_error = 0.0;
    for (;;) {
      to_agent_observation(task_observation, plan.velocity_goal, episode.goal, observation.data());
      agent.act(observation.data(), /*deterministic=*/true, action_float.data());
      for (int i = 0; i < action_size; ++i) action[i] = action_float[i];
      const mujoco::LocomotionStep step = environment.step(action.data(), task_observation.data());
      episode.episode_return += plan.velocity_goal
                                    ? mujoco::velocity_goal_reward(step.terms, step.forward_velocity, episode.goal)
                                    : step.reward;
      const double error = std::abs(step.forward_velocity - episode.goal);
      velocity_error += error;
      episode_velocity_error += error;
      velocity_sum += step.forward_velocity;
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
