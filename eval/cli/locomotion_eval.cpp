#include "locomotion_eval.hpp"

#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/settings.hpp"
#include "uavbench/mujoco/locomotion_task.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/training/policy_evaluation.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"
#include "uavbench/rl/training/mujoco_task.hpp"

namespace uavbench::cli {

namespace {

// What run.json says of the run, where it is there to say it: its seed and
// the loop's settings (eval_episodes, max_episode_steps), read through the
// loop's own declarations; without run.json, the loop's defaults.
struct RunFacts {
  std::optional<std::uint64_t> seed;
  rl::TrainerConfig loop;  // as a loop counted in steps declares it
};

RunFacts read_run_facts(const std::string& policy_dir) {
  RunFacts facts;
  const std::string run_json = kTrainRunFile.in_out(policy_dir).string();
  if (!std::filesystem::exists(run_json)) return facts;
  TrainRunRecord run;
  try {
    run = nlohmann::json::parse(read_file(run_json)).get<TrainRunRecord>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(run_json + ": not a training run's record (" + e.what() + ")");
  }
  facts.seed = run.seed;
  Settings loop_settings;
  facts.loop.declare(loop_settings, rl::LoopDefaults::Unit::kStep);
  for (const auto& [key, value] : run.config) {
    if (loop_settings.has(key)) loop_settings.set(key, value, run_json);  // the agent's settings are not the loop's
  }
  return facts;
}

// episodes.csv: one row per episode; goal and velocity_error only with velocity goals.
std::string episodes_csv(const std::vector<rl::EvaluationEpisode>& episodes, bool velocity_goal) {
  std::string text = std::string("episode,") + (velocity_goal ? "goal," : "") +
                     "episode_return,steps,terminated,mean_velocity" + (velocity_goal ? ",velocity_error" : "") + "\n";
  for (const rl::EvaluationEpisode& e : episodes) {
    text += std::to_string(e.index) + ',';
    if (velocity_goal) text += format_double(e.goal[0]) + ',';
    text += format_double(e.episode_return) + ',' + std::to_string(e.steps) + ',' + (e.terminated ? "1" : "0") + ',' +
            format_double(e.mean_info[rl::MujocoTask::kInfoVelocity]);
    if (velocity_goal) text += ',' + format_double(e.goal_error);
    text += '\n';
  }
  return text;
}

}  // namespace

int run_locomotion_eval(const LocomotionEvalOptions& options) {
  const rl::LocomotionScene scene = rl::parse_locomotion_scene(options.scene);
  const std::string& file = options.policy_file;
  const RunFacts facts = read_run_facts(options.policy);
  rl::EvaluationPlan plan;
  if (options.seed) {
    plan.run_seed = *options.seed;
  } else if (facts.seed) {
    plan.run_seed = *facts.seed;
  } else {
    throw InputError("--policy " + options.policy + ": no run.json to take the run's seed (its evaluation starts) from; give --seed");
  }
  plan.episodes = options.episodes.value_or(facts.loop.eval_episodes);
  if (plan.episodes < 1) throw InputError("--episodes: must be >= 1");

  rl::MujocoTask task(mujoco::find_locomotion_task(scene.task), facts.loop.max_episode_steps, scene.velocity_goal);
  if (scene.velocity_goal) plan.goals = task.evaluation_goals(plan.episodes);
  rl::LoadedPolicy policy = rl::load_policy_file(file);
  const int observation_size = task.observation_size();
  const rl::AgentContext& context = policy.info.context;
  if (context.observation_size != observation_size || context.action_size != task.action_size()) {
    throw InputError(file + ": a policy with observation size " + std::to_string(context.observation_size) +
                     " and action size " + std::to_string(context.action_size) + " cannot run " + options.scene + " (" +
                     std::to_string(observation_size) + " and " + std::to_string(task.action_size()) +
                     "): it was trained on another task");
  }
  create_output_directory(options.out, "--out");
  std::cerr << "uavbench eval: scene " << options.scene << ", policy " << file << " (" << policy.info.agent_name
            << "), " << plan.episodes << " deterministic episodes from the evaluation starts of seed " << plan.run_seed
            << ", time limit " << facts.loop.max_episode_steps << " steps, out " << options.out << '\n';

  const rl::PolicyEvaluation evaluation = rl::evaluate_policy(*policy.agent, task, plan);
  int terminated = 0;
  for (const rl::EvaluationEpisode& e : evaluation.episodes) terminated += e.terminated ? 1 : 0;
  nlohmann::json summary;
  summary["scene"] = options.scene;
  summary["source"] = file;
  summary["agent"] = policy.info.agent_name;
  summary["seed"] = plan.run_seed;
  summary["episodes"] = plan.episodes;
  summary["max_episode_steps"] = facts.loop.max_episode_steps;
  summary["mean_return"] = evaluation.row.episode_return;
  summary["std_return"] = evaluation.row.std_return;
  summary["min_return"] = evaluation.row.min_return;
  summary["max_return"] = evaluation.row.max_return;
  summary["mean_steps"] = evaluation.row.mean_steps;
  summary["terminated_episodes"] = terminated;  // ended by the task (fallen) before the time limit
  if (scene.velocity_goal) summary["velocity_error"] = evaluation.row.velocity_error;

  const std::filesystem::path out(options.out);
  FileBatch outputs;
  outputs.add(kEvalEpisodesFile.in_out(out).string(), episodes_csv(evaluation.episodes, scene.velocity_goal));
  outputs.add(kEvalSummaryFile.in_out(out).string(), cell_file_text(summary));
  outputs.commit();
  std::cout << summary.dump() << '\n';
  return 0;
}

}  // namespace uavbench::cli
