#include "training_run.hpp"

// TrainingRun (training_run.hpp): what it saves (training_state.bin,
// policy.bin) and writes (the tables, run.json, progress lines), and how it ends.

namespace uavbench::rl {

namespace {

// One record per demonstration, except that a library's entries, and
// DAgger's labels (each of which follow each other, with one spec), make
// one record together; its returns are the means over those that land
// clean (in the training environment, and on the scene's own).
std::vector<DemonstrationRecord> demonstration_records(const std::vector<DemonstrationInput>& inputs) {
  std::vector<DemonstrationRecord> records;
  for (std::size_t i = 0; i < inputs.size();) {
    if (!inputs[i].goal) {
      records.push_back(inputs[i++].record);
      continue;
    }
    DemonstrationRecord group = inputs[i].record;
    group.planning_time_s = 0.0;
    group.episode_return = 0.0;
    group.steps = 0;
    group.landed = true;
    group.collided = false;
    if (group.on_scene) *group.on_scene = {0.0, true, false};
    const std::size_t first = i;
    int clean_on_scene = 0;
    for (; i < inputs.size() && inputs[i].goal && inputs[i].spec == inputs[first].spec; ++i) {
      const DemonstrationRecord& entry = inputs[i].record;
      ++group.entries;
      group.entries_clean += entry.landed && !entry.collided ? 1 : 0;
      group.planning_time_s += entry.planning_time_s;
      if (entry.landed && !entry.collided) group.episode_return += entry.episode_return;
      group.steps += entry.steps;
      group.landed = group.landed && entry.landed;
      group.collided = group.collided || entry.collided;
      if (group.on_scene && entry.on_scene) {
        if (entry.on_scene->landed_clean()) {
          group.on_scene->episode_return += entry.on_scene->episode_return;
          ++clean_on_scene;
        }
        group.on_scene->landed = group.on_scene->landed && entry.on_scene->landed;
        group.on_scene->collided = group.on_scene->collided || entry.on_scene->collided;
      }
    }
    group.episode_return = group.entries_clean > 0 ? group.episode_return / group.entries_clean : kNotMeasured;
    if (group.on_scene) {
      group.on_scene->episode_return = clean_on_scene > 0 ? group.on_scene->episode_return / clean_on_scene : kNotMeasured;
    }
    records.push_back(std::move(group));
  }
  return records;
}

}  // namespace

// --- Checkpoints (training_state.hpp) -------------------------------------

void TrainingRun::save_state() {
  identity_.trainer_settings = recorded_trainer_settings();
  // Without demonstrations no section at all: the file is what it was before they existed.
  std::function<void(BinaryWriter&)> demonstration_section;
  if (has_demonstrations()) demonstration_section = [this](BinaryWriter& out) { save_demonstrations(out); };
  save_training_state(file(kTrainStateFile), training_state_kind(counted_in_steps()), identity_, policy_info(),
                      *agent_, history_, wall_s(), generators_, *buffer_, demonstration_section);
}

// The training state and the policy, the pair a stopped run continues from.
void TrainingRun::save_checkpoint() {
  save_state();
  save_policy_file(file(kTrainPolicyFile), policy_info(), *agent_);
  checkpoint_episode_ = history_.episode;
  checkpoint_steps_ = history_.env_steps;
  checkpoint_saved_ = true;
}

PolicyInfo TrainingRun::policy_info() const {
  PolicyInfo info;
  info.agent_name = agent_name_;
  info.agent_settings = recorded_agent_settings();
  info.context = agent_->context();
  // Observations of other environments go to the agent as they are (the
  // SB3 zoo does not normalise MuJoCo's for SAC/TD3 either); these two
  // fields are the UAV scene's.
  info.normalizer = task_ ? task_->normalizer() : ObservationNormalizer::identity();
  if (task_) info.action_scaling = task_->scaling();
  info.episode = history_.episode;
  return info;
}

SettingList TrainingRun::recorded_agent_settings() const { return rl::recorded_agent_settings(agent_->settings()); }

// --- How a run ends ---------------------------------------------------------

// The tables end where the kept checkpoint does.
TrainResult TrainingRun::stop_diverged() {
  TrainResult result;
  result.status = TrainStatus::kDiverged;
  const std::string at = counted_in_steps() ? "step " + std::to_string(history_.env_steps)
                                            : "episode " + std::to_string(history_.episode);
  const std::string kept = counted_in_steps() ? file(kTrainStateFile) + " (step " + std::to_string(checkpoint_steps_)
                                              : file(kTrainPolicyFile) + " (episode " + std::to_string(checkpoint_episode_);
  result.message = "training diverged at " + at + " (" + divergence_ + "); " +
                   (checkpoint_saved_ ? "the last good checkpoint is " + kept + ")"
                                      : std::string("no checkpoint had been saved yet"));
  history_.episode = checkpoint_episode_;
  history_.curve.resize(static_cast<std::size_t>(history_.episode));
  // An evaluation after the checkpoint: at a later episode's end, or in a
  // later step of the episode the checkpoint ended.
  while (!history_.evals.empty() && (history_.evals.back().episode > history_.episode ||
                                     history_.evals.back().env_steps > checkpoint_steps_)) {
    history_.evals.pop_back();
  }
  if (counted_in_steps()) history_.env_steps = checkpoint_steps_;
  write_outputs(to_string(TrainStatus::kDiverged));
  result.episodes_done = history_.episode;
  if (counted_in_steps()) result.steps_done = history_.env_steps;
  return result;
}

// The final policy, on a flyable scene its deterministic path, and the
// tables. Counted in steps, the final result is the last periodic
// evaluation: one more at the end would fall at a step that a longer run
// (resumed past this one's budget) never evaluates, and the two would differ.
TrainResult TrainingRun::finish() {
  save_checkpoint();
  TrainResult result;
  result.status = TrainStatus::kComplete;
  result.episodes_done = history_.episode;
  if (!task_) {
    write_outputs(to_string(TrainStatus::kComplete));
    result.steps_done = history_.env_steps;
    result.final_return =
        history_.evals.empty() ? std::numeric_limits<double>::quiet_NaN() : history_.evals.back().episode_return;
    return result;
  }
  if (history_.best_episode < 0) save_policy_file(file(kTrainBestFile), policy_info(), *agent_);
  const PolicyRollout final_rollout = rollout_policy(*agent_, task_->normalizer(), task_->scaling(), *eval_scene_);
  write_outputs(to_string(TrainStatus::kComplete), final_rollout);
  result.training_successes = history_.training_successes();
  result.final_return = final_rollout.total_return;
  result.final_success = final_rollout.success;
  return result;
}

// --- Outputs (training_log.hpp, core/cell_files.hpp) ----------------------

void TrainingRun::write_outputs(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const {
  FileBatch batch;
  const TableColumns columns = table_columns();
  if (final_rollout) batch.add(file(kTrainPathFile), path_csv(final_rollout->path));
  batch.add(file(kTrainCurveFile), curve_csv(history_.curve, columns));
  batch.add(file(kTrainEvalsFile), evals_csv(history_.evals, columns));
  if (loop_.train_freq == LoopDefaults::Unit::kEpisode) batch.add(file(kTrainLossesFile), losses_csv(history_.losses));
  batch.add(file(kTrainRunFile), run_json(status, final_rollout));
  batch.commit();
}

std::string TrainingRun::run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const {
  TrainRunRecord run;
  run.command_line = request_.command_line;
  run.status = status;
  run.agent = agent_name_;
  run.scene = identity_.scene_source;
  run.seed = identity_.seed;
  // Counted in steps, `episodes` is the episodes done (the budget is in `locomotion`).
  run.episodes = counted_in_steps() ? history_.episode : identity_.target_episodes;
  run.episodes_done = history_.episode;
  run.threads = request_.threads;
  for (const auto& [key, value] : recorded_trainer_settings()) run.config[key] = value;
  for (const auto& [key, value] : recorded_agent_settings()) run.config[key] = value;
  run.versions = {kVersion, eigen_version(), math_backend(), kCompiler, kCheckpointFormatVersion};
  const std::uint64_t updates = history_.updates;
  run.timings = {wall_s(), history_.update_s, updates, history_.env_steps,
                 updates ? 1e3 * history_.update_s / static_cast<double>(updates) : 0.0};
  run.results.evaluations = history_.evals.size();
  if (!divergence_.empty()) run.divergence = divergence_;
  if (counted_in_steps()) {
    if (!history_.evals.empty()) run.results.best_eval_return = history_.best_return;
    TrainRunRecord::Locomotion l;
    l.target_steps = identity_.target_steps;
    l.steps_done = history_.env_steps;
    l.eval_episodes = config_.eval_episodes;
    if (!history_.evals.empty()) {
      const EvalRow& last = history_.evals.back();
      l.final_eval_return = last.episode_return;
      l.final_eval_std = last.std_return;
      l.best_eval_return = history_.best_return;
      l.best_eval_steps = history_.best_env_steps;
      if (draws_goals_) l.final_velocity_error = last.velocity_error;
    }
    l.env_s = history_.env_s;
    l.her_relabels = relabels();
    run.locomotion = l;
    return cell_file_text(run);
  }
  run.results.training_successes = history_.training_successes();
  run.results.evals_landed_last10 = history_.evaluations_landed(10);
  if (history_.best_episode >= 0) run.results.best_eval_return = history_.best_return;
  run.results.best_eval_episode = history_.best_episode;
  if (final_rollout) {
    run.results.final_return = final_rollout->total_return;
    run.results.final_success = final_rollout->success;
    run.results.final_steps = final_rollout->steps;
    run.results.final_collided = final_rollout->collided;
  }
  run.demonstrations = demonstration_records(demonstration_inputs_);
  return cell_file_text(run);
}

void TrainingRun::log_start() const {
  std::cerr << "train: agent " << agent_name_ << ", scene " << identity_.scene_source << ", seed " << identity_.seed;
  if (counted_in_steps()) {
    std::cerr << ", steps " << history_.env_steps << " -> " << identity_.target_steps;
  } else {
    std::cerr << ", episodes " << history_.episode << " -> " << identity_.target_episodes;
  }
  std::cerr << ", observation " << observation_size() << ", action " << action_size() << ", " << request_.threads
            << " math thread(s), backend " << math_backend() << ", out " << out_dir_ << "\n  settings:";
  for (const auto& [key, value] : recorded_trainer_settings()) std::cerr << ' ' << key << '=' << value;
  for (const auto& [key, value] : recorded_agent_settings()) std::cerr << ' ' << key << '=' << value;
  std::cerr << std::endl;
  if (!environment_->goals() && parse_her_strategy(config_.her) != HerStrategy::kNone) {
    std::cerr << "train: note: " << identity_.scene_source << " has no goal, so HER has nothing to relabel: "
              << agent_name_ << " trains here exactly as its agent without HER (sacher as sac)" << std::endl;
  }
}

void TrainingRun::log_progress() const {
  const double session_s = std::max(1e-9, seconds_since(session_start_));
  ProgressLine line{agent_name_, identity_.scene_source, identity_.seed,
                    counted_in_steps() ? identity_.target_steps : static_cast<std::uint64_t>(identity_.target_episodes),
                    wall_s(),
                    counted_in_steps() ? static_cast<double>(history_.env_steps - session_first_step_) / session_s
                                       : (history_.episode - session_first_episode_) / session_s,
                    last_losses_.alpha};
  if (curriculum_) {
    line.curriculum_start = curriculum_->current_start();
    line.curriculum_states = curriculum_->states();
  }
  print_progress(line, history_, counted_in_steps());
}

}  // namespace uavbench::rl
