#include "uavbench/rl/training/locomotion_trainer.hpp"

#include "off_policy_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/version.hpp"
#include "uavbench/mujoco/mujoco_environment.hpp"
#include "uavbench/mujoco/portable_random.hpp"
#include "uavbench/mujoco/velocity_goal.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/policy_evaluation.hpp"
#include "uavbench/rl/training/training_state.hpp"
#include "uavbench/rl/nn/math_backend.hpp"
#include "uavbench/rl/nn/random.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/training/resume_check.hpp"
#include "uavbench/rl/training/hindsight_relabeller.hpp"
#include "uavbench/rl/training/mujoco_task.hpp"

namespace uavbench::rl {

namespace {

constexpr const char* kVelocitySuffix = "-velocity";

// A MuJoCo task's run of the off-policy loop (off_policy_loop.hpp): one
// gradient step after every environment step past the warm-up, a budget
// of environment steps, evaluations and progress lines every so many steps.
class LocomotionRun final : public OffPolicyLoop {
 public:
  explicit LocomotionRun(const TrainRequest& request);

 private:
  // OffPolicyLoop: SB3's loop, an update after every step and a cadence
  // of steps (LocomotionConfig).
  Schedule schedule() const override {
    return {LoopDefaults::Unit::kStep, LoopDefaults::Unit::kStep, config_.eval_every_steps,
            config_.progress_every_steps, static_cast<std::uint64_t>(config_.warmup_steps)};
  }
  Progress progress() const override {
    return {history_.episode, history_.env_steps, history_.env_steps < identity_.target_steps};
  }
  void begin_episode() override;
  bool step_and_store() override;
  void record_updates(int count, double seconds, const LossAverager& losses) override;
  void evaluate() override;
  bool checkpoint_due() const override {
    return history_.env_steps >= last_checkpoint_steps_ + static_cast<std::uint64_t>(config_.checkpoint_every_steps);
  }
  void save_checkpoint() override;
  void begin_session() override { session_first_step_ = history_.env_steps; }
  std::string running_record() const override { return run_json("running"); }
  void write_status(const std::string& status) const override { write_outputs(status); }
  void log_start() const override;
  void log_progress() const override;
  TrainResult stop_diverged() override;
  TrainResult finish() override;

  void start_fresh() override;
  void resume_from(const std::string& file) override;
  void build();
  double training_goal(int episode) const;
  void end_episode(bool terminated);
  PolicyInfo policy_info() const;
  void write_outputs(const std::string& status) const;
  std::string run_json(const std::string& status) const;
  double wall_s() const { return history_.wall_before_s + seconds_since(session_start_); }
  bool has_goal() const { return scene_.velocity_goal; }
  bool relabels() const { return has_goal() && parse_her_strategy(config_.her) != HerStrategy::kNone; }

  LocomotionIdentity identity_;
  LocomotionScene scene_;
  LocomotionConfig config_;

  std::unique_ptr<MujocoTask> task_;  // the training environment, as HER relabels it
  std::unique_ptr<MujocoTask> eval_task_;
  mujoco::VelocityGoalRange goal_range_;
  int observation_size_ = 0;       // what the agent sees
  int action_size_ = 0;
  LocomotionHistory history_;

  // The episode in flight (never saved: checkpoints fall between episodes).
  std::vector<float> observation_, next_observation_, action_;
  std::vector<double> info_;
  double goal_ = 0.0;
  LocomotionEpisodeRow row_;
  double velocity_sum_ = 0.0;
  GoalEpisode goal_episode_;

  std::uint64_t last_checkpoint_steps_ = 0;
  std::uint64_t session_first_step_ = 0;
};

LocomotionRun::LocomotionRun(const TrainRequest& request) : OffPolicyLoop(request) {
  config_.declare(trainer_settings_);
  start_or_resume();
}

void LocomotionRun::start_fresh() {
  if (request_.episodes != 0) {
    throw InputError("--episodes is for UAV scenes; a MuJoCo task (" + request_.scene + ") trains for --steps");
  }
  if (request_.steps == 0) throw InputError("--steps must be a positive number of environment steps");
  if (!request_.demonstrations.empty()) throw InputError("--demonstrations are paths of a UAV scene, not of " + request_.scene);
  scene_ = parse_locomotion_scene(request_.scene);
  const AgentRegistry::Entry& entry = AgentRegistry::instance().find(request_.agent);
  agent_name_ = entry.name;
  identity_.scene = request_.scene;
  identity_.seed = request_.seed;
  identity_.target_steps = request_.steps;
  agent_ = entry.make();
  apply_settings(entry.defaults);
  apply_settings(request_.settings);
  build();
  agent_->setup({observation_size_, action_size_, identity_.seed});
}

void LocomotionRun::resume_from(const std::string& state_file) {
  TrainingStateReader state(state_file, CheckpointKind::kLocomotionState);
  identity_ = state.read_locomotion_identity();
  for (const auto& [key, value] : identity_.trainer_settings) trainer_settings_.set(key, value, "train");
  LoadedPolicy policy = state.read_policy();
  agent_name_ = policy.info.agent_name;
  agent_ = std::move(policy.agent);
  check_resume_matches(request_, {agent_name_, identity_.scene, identity_.seed});
  if (request_.episodes != 0) throw InputError("--episodes is for UAV scenes; a MuJoCo run resumes to --steps");
  if (request_.steps > 0) identity_.target_steps = request_.steps;
  scene_ = parse_locomotion_scene(identity_.scene);
  build();
  state.read_history(&history_, &generators_);
  state.read_buffer(buffer_.get());
  state.finish();
  if (identity_.target_steps < history_.env_steps) {
    throw InputError("cannot resume to " + std::to_string(identity_.target_steps) + " steps: the run already has " +
                     std::to_string(history_.env_steps));
  }
  last_checkpoint_steps_ = history_.env_steps;
}

void LocomotionRun::build() {
  const mujoco::LocomotionTask& task = mujoco::find_locomotion_task(scene_.task);
  task_ = std::make_unique<MujocoTask>(task, config_.max_episode_steps, has_goal());
  eval_task_ = std::make_unique<MujocoTask>(task, config_.max_episode_steps, has_goal());
  goal_range_ = task_->goal_range();
  observation_size_ = task_->observation_size();
  action_size_ = task_->action_size();
  buffer_ = std::make_unique<ReplayBuffer>(config_.buffer_capacity, observation_size_, action_size_);
  if (has_goal()) {
    relabeller_ = std::make_unique<HindsightRelabeller>(parse_her_strategy(config_.her), config_.her_goals, *task_);
  }
  batch_ = Batch(observation_size_, action_size_, agent_->batch_size());
  generators_.replay = make_generator(identity_.seed, RandomStream::kReplaySampling);
  generators_.her = make_generator(identity_.seed, RandomStream::kHindsightGoals);
  generators_.warmup = make_generator(identity_.seed, RandomStream::kWarmupActions);
  observation_.resize(observation_size_);
  next_observation_.resize(observation_size_);
  action_.resize(action_size_);
  info_.resize(static_cast<std::size_t>(task_->info_size()));
}

// Each training episode's target velocity, from its own seed (like its reset noise).
double LocomotionRun::training_goal(int episode) const {
  std::mt19937_64 generator(derive_seed(identity_.seed, RandomStream::kVelocityGoals) + static_cast<std::uint64_t>(episode));
  return mujoco::uniform_draw(generator, goal_range_.low, goal_range_.high);  // the same on every standard library
}

void LocomotionRun::begin_episode() {
  task_->reset(derive_seed(identity_.seed, RandomStream::kEpisodeStarts) + static_cast<std::uint64_t>(history_.episode),
               observation_.data());
  goal_ = has_goal() ? training_goal(history_.episode) : 0.0;
  if (has_goal()) task_->set_desired_goal(&goal_, observation_.data());
  row_ = LocomotionEpisodeRow{};
  row_.episode = history_.episode + 1;
  if (has_goal()) row_.goal = goal_;
  velocity_sum_ = 0.0;
  if (relabels()) goal_episode_ = GoalEpisode::start(*task_);
}

// One control step of the episode in flight, stored; true when it ended the episode.
bool LocomotionRun::step_and_store() {
  if (history_.env_steps < static_cast<std::uint64_t>(config_.warmup_steps)) {
    random_actions(action_.data(), action_size_);
  } else {
    agent_->act(observation_.data(), /*deterministic=*/false, action_.data());
  }
  const auto start = Clock::now();
  const EnvironmentStep step = task_->step(action_.data(), next_observation_.data(), info_.data());
  history_.env_s += seconds_since(start);
  ++history_.env_steps;
  const double reward = step.reward;
  if (relabels()) {
    // Stored at the episode's end, when hindsight goals can be drawn from it.
    goal_episode_.add_step(*task_, action_.data(), info_.data());
  } else {
    // The time limit is not a terminal: the target bootstraps from s'.
    buffer_->add(observation_.data(), action_.data(), static_cast<float>(reward), next_observation_.data(),
                 step.terminated);
  }
  row_.episode_return += reward;
  ++row_.steps;
  velocity_sum_ += info_[MujocoTask::kInfoVelocity];
  observation_.swap(next_observation_);
  if (!step.terminated && !step.truncated) return false;
  end_episode(step.terminated);
  return true;
}

void LocomotionRun::end_episode(bool terminated) {
  if (relabels()) relabeller_->store(goal_episode_, generators_.her, buffer_.get());
  row_.terminated = terminated;
  row_.env_steps = history_.env_steps;
  row_.mean_velocity = velocity_sum_ / std::max(1, row_.steps);
  row_.wall_s = wall_s();
  history_.curve.push_back(row_);
  ++history_.episode;
}

void LocomotionRun::record_updates(int count, double seconds, const LossAverager&) {
  history_.updates += static_cast<std::uint64_t>(count);
  history_.update_s += seconds;
}

void LocomotionRun::evaluate() {
  EvaluationPlan plan;
  plan.run_seed = identity_.seed;
  plan.episodes = config_.eval_episodes;
  if (has_goal()) plan.goals = eval_task_->evaluation_goals(plan.episodes);
  LocomotionEvalRow row = evaluate_policy(*agent_, *eval_task_, plan).row;
  row.env_steps = history_.env_steps;
  row.episode = history_.episode;
  history_.evals.push_back(row);
  if (row.mean_return > history_.best_mean_return) {
    history_.best_mean_return = row.mean_return;
    history_.best_env_steps = history_.env_steps;
    save_policy_file(file(kTrainBestFile), policy_info(), *agent_);
  }
}

PolicyInfo LocomotionRun::policy_info() const {
  PolicyInfo info;
  info.agent_name = agent_name_;
  info.agent_settings = recorded_agent_settings(agent_->settings());
  info.context = agent_->context();
  // MuJoCo observations go to the agent as they are (the SB3 zoo does not
  // normalise them for SAC/TD3 either); these two fields are the UAV scene's.
  info.normalizer = ObservationNormalizer::identity();
  info.episode = history_.episode;
  return info;
}

void LocomotionRun::save_checkpoint() {
  identity_.trainer_settings = trainer_settings_.values();
  save_training_state(file(kTrainStateFile), identity_, policy_info(), *agent_, history_, wall_s(), generators_,
                      *buffer_);
  save_policy_file(file(kTrainPolicyFile), policy_info(), *agent_);
  last_checkpoint_steps_ = history_.env_steps;
}

void LocomotionRun::write_outputs(const std::string& status) const {
  FileBatch batch;
  batch.add(file(kTrainCurveFile), locomotion_curve_csv(history_.curve, has_goal()));
  batch.add(file(kTrainEvalsFile), locomotion_evals_csv(history_.evals, has_goal()));
  batch.add(file(kTrainRunFile), run_json(status));
  batch.commit();
}

std::string LocomotionRun::run_json(const std::string& status) const {
  TrainRunRecord run;
  run.command_line = request_.command_line;
  run.status = status;
  run.agent = agent_name_;
  run.scene = identity_.scene;
  run.seed = identity_.seed;
  run.episodes = history_.episode;
  run.episodes_done = history_.episode;
  run.threads = request_.threads;
  for (const auto& [key, value] : trainer_settings_.values()) run.config[key] = value;
  for (const auto& [key, value] : policy_info().agent_settings) run.config[key] = value;
  run.versions = {kVersion, eigen_version(), math_backend(), kCompiler, kCheckpointFormatVersion};
  const std::uint64_t updates = history_.updates;
  run.timings = {wall_s(), history_.update_s, updates, history_.env_steps,
                 updates ? 1e3 * history_.update_s / static_cast<double>(updates) : 0.0};
  run.results.evaluations = history_.evals.size();
  if (!history_.evals.empty()) {
    run.results.best_eval_return = history_.best_mean_return;
  }
  TrainRunRecord::Locomotion l;
  l.target_steps = identity_.target_steps;
  l.steps_done = history_.env_steps;
  l.eval_episodes = config_.eval_episodes;
  if (!history_.evals.empty()) {
    const LocomotionEvalRow& last = history_.evals.back();
    l.final_eval_return = last.mean_return;
    l.final_eval_std = last.std_return;
    l.best_eval_return = history_.best_mean_return;
    l.best_eval_steps = history_.best_env_steps;
    if (has_goal()) l.final_velocity_error = last.velocity_error;
  }
  l.env_s = history_.env_s;
  l.her_relabels = relabels();
  run.locomotion = l;
  if (!divergence_.empty()) run.divergence = divergence_;
  return cell_file_text(run);
}

void LocomotionRun::log_start() const {
  std::cerr << "train: agent " << agent_name_ << ", scene " << identity_.scene << ", seed " << identity_.seed
            << ", steps " << history_.env_steps << " -> " << identity_.target_steps << ", observation "
            << observation_size_ << ", action " << action_size_ << ", " << request_.threads << " math thread(s), out "
            << out_dir_ << "\n  settings:";
  for (const auto& [key, value] : trainer_settings_.values()) std::cerr << ' ' << key << '=' << value;
  for (const auto& [key, value] : policy_info().agent_settings) std::cerr << ' ' << key << '=' << value;
  std::cerr << std::endl;
  if (!has_goal() && parse_her_strategy(config_.her) != HerStrategy::kNone) {
    std::cerr << "train: note: " << identity_.scene << " has no goal, so HER has nothing to relabel: " << agent_name_
              << " trains here exactly as its agent without HER (sacher as sac); the velocity-goal variant is "
              << identity_.scene << kVelocitySuffix << std::endl;
  }
}

void LocomotionRun::log_progress() const {
  const double session_s = std::max(1e-9, seconds_since(session_start_));
  print_locomotion_progress({agent_name_, identity_.scene, identity_.seed, identity_.target_steps, wall_s(),
                             static_cast<double>(history_.env_steps - session_first_step_) / session_s,
                             last_losses_.alpha},
                            history_);
}

// The tables end where the kept checkpoint does, as the UAV loop's do.
TrainResult LocomotionRun::stop_diverged() {
  TrainResult result;
  result.status = TrainStatus::kDiverged;
  const bool saved = std::filesystem::exists(file(kTrainStateFile));
  result.message = "training diverged at step " + std::to_string(history_.env_steps) + " (" + divergence_ + "); " +
                   (saved ? "the last good checkpoint is " + file(kTrainStateFile) + " (step " +
                                std::to_string(last_checkpoint_steps_) + ")"
                          : std::string("no checkpoint had been saved yet"));
  while (!history_.curve.empty() && history_.curve.back().env_steps > last_checkpoint_steps_) history_.curve.pop_back();
  while (!history_.evals.empty() && history_.evals.back().env_steps > last_checkpoint_steps_) history_.evals.pop_back();
  history_.episode = static_cast<int>(history_.curve.size());
  history_.env_steps = last_checkpoint_steps_;
  write_outputs(to_string(TrainStatus::kDiverged));
  result.episodes_done = history_.episode;
  result.steps_done = history_.env_steps;
  return result;
}

// The final result is the last periodic evaluation: one more at the end
// would fall at a step that a longer run (resumed past this one's budget)
// never evaluates, and the two would differ.
TrainResult LocomotionRun::finish() {
  save_checkpoint();
  write_outputs(to_string(TrainStatus::kComplete));
  TrainResult result;
  result.status = TrainStatus::kComplete;
  result.episodes_done = history_.episode;
  result.steps_done = history_.env_steps;
  result.final_return =
      history_.evals.empty() ? std::numeric_limits<double>::quiet_NaN() : history_.evals.back().mean_return;
  return result;
}

}  // namespace

TrainResult train_locomotion(const TrainRequest& request) {
  LocomotionRun run(request);
  return run.run();
}

}  // namespace uavbench::rl
