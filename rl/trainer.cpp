#include "uavbench/rl/trainer.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/version.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/agent_registry.hpp"
#include "uavbench/rl/checkpoint.hpp"
#include "uavbench/rl/exploring_start.hpp"
#include "uavbench/rl/hindsight_relabeller.hpp"
#include "uavbench/rl/math_backend.hpp"
#include "uavbench/rl/observation_normalizer.hpp"
#include "uavbench/rl/policy_rollout.hpp"
#include "uavbench/rl/random.hpp"
#include "uavbench/rl/replay_buffer.hpp"
#include "uavbench/rl/resume_check.hpp"
#include "uavbench/rl/training_log.hpp"
#include "uavbench/rl/training_state.hpp"

namespace uavbench::rl {

namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Everything a run needs, built once; train() drives it.
class TrainingRun {
 public:
  explicit TrainingRun(const TrainRequest& request);
  TrainResult run();

 private:
  void start_fresh();
  void resume_from(const std::string& file);
  void apply_settings(const SettingList& settings);
  void build(const std::string& scene_yaml);
  std::optional<UavState> reset_for_episode(int episode);
  int fly_and_store_episode();
  bool run_updates(int count);
  void evaluate();
  void save_state();
  void save_checkpoint();
  TrainResult stop_diverged();
  TrainResult stop_interrupted();
  TrainResult finish();
  PolicyInfo policy_info() const;
  double wall_s() const { return history_.wall_before_s + seconds_since(session_start_); }
  void log_start() const;
  void log_progress() const;
  void write_tables() const;
  // `status`: to_string(TrainStatus), or "running" while training.
  void write_run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const;
  std::string file(const std::string& name) const { return (std::filesystem::path(out_dir_) / name).string(); }

  TrainRequest request_;
  std::string out_dir_;

  // What the run is: names, settings, scene.
  std::string agent_name_;
  TrainingIdentity identity_;
  Settings trainer_settings_;
  TrainerConfig config_;
  std::unique_ptr<Agent> agent_;

  // Built from the above.
  std::unique_ptr<UavEnvironment> environment_;
  std::unique_ptr<UavEnvironment> eval_environment_;
  std::unique_ptr<ReplayBuffer> buffer_;
  std::unique_ptr<HindsightRelabeller> relabeller_;
  Batch batch_;
  ObservationNormalizer normalizer_;
  ActionScaling scaling_;
  TrainingGenerators generators_;

  // Progress, saved with the training state.
  TrainingHistory history_;
  int checkpoint_episode_ = 0;
  bool checkpoint_saved_ = false;

  // This session only.
  Clock::time_point session_start_;
  int session_first_episode_ = 0;
  UpdateLosses last_losses_;
  std::string divergence_;
};

TrainingRun::TrainingRun(const TrainRequest& request) : request_(request), out_dir_(request.out_dir) {
  if (out_dir_.empty()) throw InputError("--out DIR is required");
  config_.declare(trainer_settings_);
  if (request.resume) {
    check_resumable(request);
    resume_from(training_state_file(out_dir_));
  } else {
    check_fresh_start(request);
    start_fresh();
  }
}

void TrainingRun::apply_settings(const SettingList& settings) {
  apply_training_settings(trainer_settings_, agent_->settings(), agent_name_, settings);
}

void TrainingRun::start_fresh() {
  if (request_.episodes <= 0) throw InputError("--episodes must be a positive number");
  const AgentRegistry::Entry& entry = AgentRegistry::instance().find(request_.agent);
  agent_name_ = entry.name;
  identity_.scene_source = request_.scene;
  const Scene scene = load_scene(request_.scene);
  identity_.scene_yaml = scene_to_yaml(scene);
  identity_.seed = request_.seed;
  identity_.target_episodes = request_.episodes;
  agent_ = entry.make();
  apply_settings(entry.defaults);
  apply_settings(request_.settings);
  agent_->setup({static_cast<int>(kObservationSize), static_cast<int>(kActionSize), identity_.seed});
  build(identity_.scene_yaml);
}

void TrainingRun::build(const std::string& scene_yaml) {
  const Scene scene = parse_scene_yaml(scene_yaml, identity_.scene_source);
  environment_ = std::make_unique<UavEnvironment>(scene);
  eval_environment_ = std::make_unique<UavEnvironment>(scene);
  normalizer_ = ObservationNormalizer::for_scene(scene);
  scaling_ = ActionScaling::for_scene(scene);
  buffer_ = std::make_unique<ReplayBuffer>(config_.buffer_capacity, static_cast<int>(kObservationSize),
                                           static_cast<int>(kActionSize));
  relabeller_ = std::make_unique<HindsightRelabeller>(parse_her_strategy(config_.her), config_.her_goals,
                                                      *environment_, normalizer_);
  batch_ = Batch(static_cast<int>(kObservationSize), static_cast<int>(kActionSize), agent_->batch_size());
  generators_.replay = make_generator(identity_.seed, RandomStream::kReplaySampling);
  generators_.her = make_generator(identity_.seed, RandomStream::kHindsightGoals);
  generators_.warmup = make_generator(identity_.seed, RandomStream::kWarmupActions);
}

PolicyInfo TrainingRun::policy_info() const {
  PolicyInfo info;
  info.agent_name = agent_name_;
  info.agent_settings = agent_->settings().values();
  info.context = agent_->context();
  info.normalizer = normalizer_;
  info.action_scaling = scaling_;
  info.episode = history_.episode;
  return info;
}

// --- Checkpoints (training_state.hpp) -------------------------------------

void TrainingRun::save_state() {
  identity_.trainer_settings = trainer_settings_.values();
  save_training_state(file("training_state.bin"), identity_, policy_info(), *agent_, history_, wall_s(), generators_,
                      *buffer_);
}

// The training state and the policy, the pair a stopped run continues from.
void TrainingRun::save_checkpoint() {
  save_state();
  save_policy_file(file("policy.bin"), policy_info(), *agent_);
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
  // Not stored (the format predates it): drawn again, as it was then.
  for (CurveRow& row : history_.curve) {
    row.random_start = config_.exploring_starts > 0.0 && reset_for_episode(row.episode - 1).has_value();
  }
  state.read_buffer(buffer_.get());
  checkpoint_episode_ = history_.episode;
  checkpoint_saved_ = true;
  check_resume_target(identity_.target_episodes, history_.episode);
}

// --- One episode (Algorithm 1, lines 5-18) ------------------------------

// Resets the environment to the episode's own start and goal; with
// exploring starts, also draws the random start that replaces that start
// (the goal stays the one just drawn, so that a scene's goal range is kept).
std::optional<UavState> TrainingRun::reset_for_episode(int episode) {
  UavEnvironment& env = *environment_;
  env.reset(derive_seed(identity_.seed, RandomStream::kEpisodeStarts) + static_cast<std::uint64_t>(episode));
  return draw_exploring_start(env.scene(), env.collision_world(), env.goal(), config_.exploring_starts,
                              derive_seed(identity_.seed, RandomStream::kExploringStarts), episode);
}

int TrainingRun::fly_and_store_episode() {
  UavEnvironment& env = *environment_;
  const std::optional<UavState> explore = reset_for_episode(history_.episode);
  const UavState start = explore ? env.reset_to(*explore, env.goal()) : env.state();
  EpisodeRecord record;
  record.goal = env.goal();
  record.states.push_back(start);
  CurveRow row;
  row.episode = history_.episode + 1;
  row.random_start = explore.has_value();
  row.episode_return = env.start_reward();  // R counts r(s_0, g) too
  row.collided = env.collision_world().collides(start);
  float observation[kObservationSize];
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  int warmup_steps_in_episode = 0;
  for (;;) {
    float action = 0.0f;
    if (history_.total_steps < static_cast<std::uint64_t>(config_.warmup_steps)) {
      action = uniform(generators_.warmup);  // warm-up: uniformly random torques
      ++warmup_steps_in_episode;
    } else {
      normalizer_.apply(make_observation(env.state(), env.goal()), observation);
      agent_->act(observation, /*deterministic=*/false, &action);  // a_t ~ pi(.|s_t, g)
    }
    const StepResult step = env.step(scaling_.torque(action));
    ++history_.total_steps;
    record.actions.push_back(action);
    record.states.push_back(step.state);
    row.episode_return += step.reward;
    row.collided = row.collided || step.collision;
    if (step.done) {
      row.success = step.success;
      break;
    }
  }
  row.steps = record.transitions();
  // Store with the original goal and m hindsight goals (lines 10-18).
  relabeller_->store(record, generators_.her, buffer_.get());
  row.wall_s = history_.wall_before_s + seconds_since(session_start_);
  history_.curve.push_back(row);
  ++history_.episode;
  // As many gradient steps as environment steps, warm-up steps excepted.
  return row.steps - warmup_steps_in_episode;
}

// Lines 19-24: the gradient steps. False when a loss stopped being finite.
bool TrainingRun::run_updates(int count) {
  const auto start = Clock::now();
  for (int i = 0; i < count; ++i) {
    buffer_->sample(generators_.replay, &batch_);
    last_losses_ = agent_->update(batch_);
    ++history_.updates;
    if (!last_losses_.finite()) {
      std::ostringstream what;
      what << "critic loss " << last_losses_.critic << ", actor loss " << last_losses_.actor << ", temperature loss "
           << last_losses_.temperature;
      divergence_ = what.str();
      history_.update_s += seconds_since(start);
      return false;
    }
  }
  history_.update_s += seconds_since(start);
  return true;
}

void TrainingRun::evaluate() {
  const PolicyRollout rollout = rollout_policy(*agent_, normalizer_, scaling_, *eval_environment_);
  history_.evals.push_back({history_.episode, rollout.total_return, rollout.success, rollout.steps, rollout.collided});
  // A standard deterministic path flips between landing and missing from one
  // evaluation to the next, so the best one evaluated is kept apart.
  if (rollout.total_return > history_.best_return) {
    history_.best_return = rollout.total_return;
    history_.best_episode = history_.episode;
    save_policy_file(file("best.bin"), policy_info(), *agent_);
  }
}

// --- Outputs (training_log.hpp, core/cell_files.hpp) ----------------------

void TrainingRun::write_tables() const {
  write_curve_csv(file("curve.csv"), history_.curve, config_.exploring_starts > 0.0);
  write_evals_csv(file("evals.csv"), history_.evals);
}

void TrainingRun::write_run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const {
  TrainRunRecord run;
  run.command_line = request_.command_line;
  run.status = status;
  run.agent = agent_name_;
  run.scene = identity_.scene_source;
  run.seed = identity_.seed;
  run.episodes = identity_.target_episodes;
  run.episodes_done = history_.episode;
  run.threads = request_.threads;
  for (const auto& [key, value] : trainer_settings_.values()) run.config[key] = value;
  for (const auto& [key, value] : agent_->settings().values()) run.config[key] = value;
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
  write_file_atomically(file("run.json"), cell_file_text(run));
}

void TrainingRun::log_start() const {
  std::cerr << "train: agent " << agent_name_ << ", scene " << identity_.scene_source << ", seed " << identity_.seed
            << ", episodes " << history_.episode << " -> " << identity_.target_episodes << ", " << request_.threads
            << " math thread(s), backend " << math_backend() << ", out " << out_dir_ << "\n  settings:";
  for (const auto& [key, value] : trainer_settings_.values()) std::cerr << ' ' << key << '=' << value;
  for (const auto& [key, value] : agent_->settings().values()) std::cerr << ' ' << key << '=' << value;
  std::cerr << std::endl;
}

void TrainingRun::log_progress() const {
  const double session_s = std::max(1e-9, seconds_since(session_start_));
  print_progress({agent_name_, identity_.scene_source, identity_.seed, identity_.target_episodes, wall_s(),
                  (history_.episode - session_first_episode_) / session_s, last_losses_.alpha},
                 history_);
}

// --- How a run ends ---------------------------------------------------------

// The tables end where the kept checkpoint does.
TrainResult TrainingRun::stop_diverged() {
  TrainResult result;
  result.status = TrainStatus::kDiverged;
  result.message = "training diverged at episode " + std::to_string(history_.episode) + " (" + divergence_ + "); " +
                   (checkpoint_saved_ ? "the last good checkpoint is " + file("policy.bin") + " (episode " +
                                            std::to_string(checkpoint_episode_) + ")"
                                      : std::string("no checkpoint had been saved yet"));
  history_.episode = checkpoint_episode_;
  history_.curve.resize(static_cast<std::size_t>(history_.episode));
  while (!history_.evals.empty() && history_.evals.back().episode > history_.episode) history_.evals.pop_back();
  write_tables();
  write_run_json(to_string(TrainStatus::kDiverged), std::nullopt);
  result.episodes_done = history_.episode;
  return result;
}

TrainResult TrainingRun::stop_interrupted() {
  write_tables();
  write_run_json(to_string(TrainStatus::kInterrupted), std::nullopt);
  TrainResult result;
  result.status = TrainStatus::kInterrupted;
  result.episodes_done = history_.episode;
  result.message = "stopped at episode " + std::to_string(history_.episode) +
                   " after saving a checkpoint; continue with: uavbench train --resume " + out_dir_;
  return result;
}

// The final policy, its deterministic path, and the tables.
TrainResult TrainingRun::finish() {
  save_state();
  save_policy_file(file("policy.bin"), policy_info(), *agent_);
  if (history_.best_episode < 0) save_policy_file(file("best.bin"), policy_info(), *agent_);
  const PolicyRollout final_rollout = rollout_policy(*agent_, normalizer_, scaling_, *eval_environment_);
  write_path_csv(final_rollout.path, file("path.csv"));
  write_tables();
  write_run_json(to_string(TrainStatus::kComplete), final_rollout);
  TrainResult result;
  result.status = TrainStatus::kComplete;
  result.episodes_done = history_.episode;
  result.training_successes = history_.training_successes();
  result.final_return = final_rollout.total_return;
  result.final_success = final_rollout.success;
  return result;
}

// --- Algorithm 1 ------------------------------------------------------------

TrainResult TrainingRun::run() {
  create_output_directory(out_dir_, "--out");
  set_math_threads(request_.threads);
  session_start_ = Clock::now();
  session_first_episode_ = history_.episode;
  if (!request_.quiet) log_start();
  write_run_json("running", std::nullopt);  // marks the directory as a run from the start

  while (history_.episode < identity_.target_episodes) {
    // Collect an episode; store its transitions with the original goal and
    // m hindsight goals (lines 5-18).
    const int updates = fly_and_store_episode();
    // Update every step (lines 19-24).
    if (!run_updates(updates)) return stop_diverged();
    // Evaluate every K episodes.
    if (history_.episode % config_.eval_every == 0) {
      evaluate();
      write_tables();
      write_run_json("running", std::nullopt);
    }
    if (!request_.quiet &&
        (history_.episode % config_.progress_every == 0 || history_.episode == identity_.target_episodes)) {
      log_progress();
    }
    const bool stop = g_stop_requested != 0;
    if (stop || history_.episode % config_.checkpoint_every == 0) save_checkpoint();
    if (stop && history_.episode < identity_.target_episodes) return stop_interrupted();
  }
  return finish();
}

}  // namespace

void check_training_settings(const std::string& agent, const SettingList& settings) {
  const AgentRegistry::Entry& entry = AgentRegistry::instance().find(agent);
  TrainerConfig config;
  Settings trainer;
  config.declare(trainer);
  const std::unique_ptr<Agent> made = entry.make();
  apply_training_settings(trainer, made->settings(), entry.name, entry.defaults);
  apply_training_settings(trainer, made->settings(), entry.name, settings);
}

TrainResult train(const TrainRequest& request) {
  TrainingRun run(request);
  return run.run();
}

void request_training_stop() { g_stop_requested = 1; }
void clear_training_stop() { g_stop_requested = 0; }

}  // namespace uavbench::rl
