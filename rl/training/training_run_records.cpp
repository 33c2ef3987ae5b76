#include "training_run.hpp"

// TrainingRun (training_run.hpp): what it saves (training_state.bin,
// policy.bin) and writes (the tables, run.json, progress lines).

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
  save_training_state(file(kTrainStateFile), identity_, policy_info(), *agent_, history_, wall_s(), generators_,
                      *buffer_, demonstration_section);
}

// The training state and the policy, the pair a stopped run continues from.
void TrainingRun::save_checkpoint() {
  save_state();
  save_policy_file(file(kTrainPolicyFile), policy_info(), *agent_);
  checkpoint_episode_ = history_.episode;
  checkpoint_saved_ = true;
}

void TrainingRun::resume_from(const std::string& state_file) {
  TrainingStateReader state(state_file);
  identity_ = state.read_identity();
  for (const auto& [key, value] : identity_.trainer_settings) trainer_settings_.set(key, value, "train");
  LoadedPolicy policy = state.read_policy();
  agent_name_ = policy.info.agent_name;
  agent_ = std::move(policy.agent);
  check_resume_matches(request_, {agent_name_, identity_.scene_source, identity_.seed});
  if (request_.episodes > 0) identity_.target_episodes = request_.episodes;
  build(identity_.scene_yaml);
  state.read_history(&history_, &generators_);
  state.read_buffer(buffer_.get());
  // Exploring starts are not stored (the format predates them): drawn again,
  // as they were then. Starts on a demonstration are in its section.
  for (CurveRow& row : history_.curve) {
    row.random_start = config_.exploring_starts > 0.0 && reset_for_episode(row.episode - 1).has_value();
  }
  if (state.has_demonstration_section()) load_demonstrations(state.demonstration_section());
  state.finish();
  checkpoint_episode_ = history_.episode;
  checkpoint_saved_ = true;
  check_resume_target(identity_.target_episodes, history_.episode);
}

// --- Outputs (training_log.hpp, core/cell_files.hpp) ----------------------

void TrainingRun::write_outputs(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const {
  FileBatch batch;
  if (final_rollout) batch.add(file(kTrainPathFile), path_csv(final_rollout->path));
  batch.add(file(kTrainCurveFile), curve_csv(history_.curve, has_random_starts()));
  batch.add(file(kTrainEvalsFile), evals_csv(history_.evals));
  batch.add(file(kTrainLossesFile), losses_csv(history_.losses));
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
  run.episodes = identity_.target_episodes;
  run.episodes_done = history_.episode;
  run.threads = request_.threads;
  for (const auto& [key, value] : recorded_trainer_settings()) run.config[key] = value;
  for (const auto& [key, value] : recorded_agent_settings()) run.config[key] = value;
  run.versions = {kVersion, eigen_version(), math_backend(), kCompiler, kCheckpointFormatVersion};
  const std::uint64_t updates = history_.updates;
  run.timings = {wall_s(), history_.update_s, updates, history_.total_steps,
                 updates ? 1e3 * history_.update_s / static_cast<double>(updates) : 0.0};
  run.results.training_successes = history_.training_successes();
  run.results.evaluations = history_.evals.size();
  run.results.evals_landed_last10 = history_.evaluations_landed(10);
  if (history_.best_episode >= 0) run.results.best_eval_return = history_.best_return;
  run.results.best_eval_episode = history_.best_episode;
  if (final_rollout) {
    run.results.final_return = final_rollout->total_return;
    run.results.final_success = final_rollout->success;
    run.results.final_steps = final_rollout->steps;
    run.results.final_collided = final_rollout->collided;
  }
  if (!divergence_.empty()) run.divergence = divergence_;
  run.demonstrations = demonstration_records(demonstration_inputs_);
  return cell_file_text(run);
}

void TrainingRun::log_start() const {
  std::cerr << "train: agent " << agent_name_ << ", scene " << identity_.scene_source << ", seed " << identity_.seed
            << ", episodes " << history_.episode << " -> " << identity_.target_episodes << ", " << request_.threads
            << " math thread(s), backend " << math_backend() << ", out " << out_dir_ << "\n  settings:";
  for (const auto& [key, value] : recorded_trainer_settings()) std::cerr << ' ' << key << '=' << value;
  for (const auto& [key, value] : recorded_agent_settings()) std::cerr << ' ' << key << '=' << value;
  std::cerr << std::endl;
}

void TrainingRun::log_progress() const {
  const double session_s = std::max(1e-9, seconds_since(session_start_));
  ProgressLine line{agent_name_, identity_.scene_source, identity_.seed, identity_.target_episodes, wall_s(),
                    (history_.episode - session_first_episode_) / session_s, last_losses_.alpha};
  if (curriculum_) {
    line.curriculum_start = curriculum_->current_start();
    line.curriculum_states = curriculum_->states();
  }
  print_progress(line, history_);
}

}  // namespace uavbench::rl
