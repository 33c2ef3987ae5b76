#include "uavbench/rl/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/version.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/agent_registry.hpp"
#include "uavbench/rl/checkpoint.hpp"
#include "uavbench/rl/demonstration.hpp"
#include "uavbench/rl/demonstration_buffer.hpp"
#include "uavbench/rl/environment_registry.hpp"
#include "uavbench/rl/exploring_start.hpp"
#include "uavbench/rl/hindsight_relabeller.hpp"
#include "uavbench/rl/locomotion_trainer.hpp"
#include "uavbench/rl/math_backend.hpp"
#include "uavbench/rl/observation_normalizer.hpp"
#include "uavbench/rl/policy_rollout.hpp"
#include "uavbench/rl/random.hpp"
#include "uavbench/rl/replay_buffer.hpp"
#include "uavbench/rl/resume_check.hpp"
#include "uavbench/rl/reverse_curriculum.hpp"
#include "uavbench/rl/training_log.hpp"
#include "uavbench/rl/training_state.hpp"
#include "uavbench/rl/uav_task.hpp"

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
  void replay_demonstrations(bool fresh);
  void save_demonstrations(BinaryWriter& out) const;
  void load_demonstrations(BinaryReader& in);
  bool has_demonstrations() const { return !demonstration_inputs_.empty(); }
  // The agent's inputs: the paper's seven, or nine with goal features.
  int observation_size() const { return ObservationNormalizer::size_for(config_.goal_features); }
  bool has_random_starts() const { return config_.exploring_starts > 0.0 || curriculum_ != nullptr; }
  std::optional<int> curriculum_start(int episode) const;
  SettingList recorded_trainer_settings() const;
  SettingList recorded_agent_settings() const;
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
  // The tables and run.json, written together (FileBatch): a run's
  // directory never has a path or tables that its run.json does not describe.
  // `status`: to_string(TrainStatus), or "running" while training.
  void write_outputs(const std::string& status, const std::optional<PolicyRollout>& final_rollout = std::nullopt) const;
  std::string run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const;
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
  std::unique_ptr<UavTask> task_;  // the learner's scene (learner_scene()), as HER relabels it
  std::unique_ptr<UavEnvironment> eval_environment_;
  std::unique_ptr<ReplayBuffer> buffer_;
  std::unique_ptr<HindsightRelabeller> relabeller_;
  Batch batch_;
  ObservationNormalizer normalizer_;
  ActionScaling scaling_;
  TrainingGenerators generators_;

  // Demonstrations (docs/learners.md, "Demonstrations"): what was handed in
  // (saved), their replays, their own buffer (saved) and the reverse
  // curriculum along the best one that lands (saved). All empty without.
  std::vector<DemonstrationInput> demonstration_inputs_;
  std::vector<Demonstration> demonstrations_;
  std::unique_ptr<DemonstrationBuffer> demonstration_buffer_;
  std::unique_ptr<ReverseCurriculum> curriculum_;
  int curriculum_demonstration_ = -1;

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
  agent_->setup({observation_size(), static_cast<int>(kActionSize), identity_.seed});
  build(identity_.scene_yaml);
  demonstration_inputs_ = request_.demonstrations;
  replay_demonstrations(/*fresh=*/true);
}

// Replays every demonstration in the training environment; a fresh run
// stores their transitions (with HER) into a buffer sized exactly for them
// and warns once for each that does not land clean, a resumed one loads that
// buffer from its state instead. The curriculum follows the landing
// demonstration with the highest return.
void TrainingRun::replay_demonstrations(bool fresh) {
  if (!has_demonstrations()) return;
  demonstrations_.clear();
  int capacity = 0;
  for (DemonstrationInput& input : demonstration_inputs_) {
    const DemonstrationSource source = parse_demonstration_source(input.spec);
    Demonstration demo = replay_demonstration(source, input.path, task_->uav(), scaling_);
    input.record.source = input.spec;
    input.record.episode_return = demo.episode_return;
    input.record.landed = demo.landed;
    input.record.collided = demo.collided;
    input.record.steps = demo.steps;
    // Scored on the scene's own too, as the learner's paths are.
    if (trains_on_another_scene(config_)) {
      const Demonstration on_scene = replay_demonstration(source, input.path, *eval_environment_, scaling_);
      input.record.on_scene = DemonstrationRecord::SceneReplay{on_scene.episode_return, on_scene.landed, on_scene.collided};
    }
    if (fresh && (!demo.landed || demo.collided)) {
      std::cerr << "train: warning: demonstration " << input.spec
                << (demo.landed ? " lands but collides" : demo.collided ? " collides and does not land" : " does not land")
                << " (return " << demo.episode_return << "); it is used all the same" << std::endl;
    }
    capacity += demo.episode.transitions() * (1 + relabeller_->goals_per_transition());
    demonstrations_.push_back(std::move(demo));
  }
  demonstration_buffer_ = std::make_unique<DemonstrationBuffer>(
      capacity, observation_size(), static_cast<int>(kActionSize), config_.demo_fraction);
  if (fresh) {
    for (const Demonstration& demo : demonstrations_) {
      relabeller_->store(task_->goal_episode(demo.episode), generators_.her, &demonstration_buffer_->transitions());
    }
  }
  curriculum_demonstration_ = -1;
  for (std::size_t i = 0; i < demonstrations_.size(); ++i) {
    const Demonstration& demo = demonstrations_[i];
    if (!demo.landed || demo.collided) continue;
    if (curriculum_demonstration_ < 0 || demo.episode_return > demonstrations_[curriculum_demonstration_].episode_return) {
      curriculum_demonstration_ = static_cast<int>(i);
    }
  }
  curriculum_.reset();
  if (curriculum_demonstration_ >= 0 && config_.demo_starts > 0.0) {
    const ReverseCurriculum::Settings settings{config_.demo_starts, config_.demo_start_threshold,
                                               config_.demo_start_window, config_.demo_start_step,
                                               config_.demo_start_exit_rate, config_.demo_starts_after};
    curriculum_ = std::make_unique<ReverseCurriculum>(
        settings, static_cast<int>(demonstrations_[curriculum_demonstration_].episode.states.size()));
  }
}

// The demonstration section of training_state.bin: for each demonstration
// its spec, planner record and path (replayed again on resume, which gives
// the same flight to the bit), then their buffer and the curriculum.
void TrainingRun::save_demonstrations(BinaryWriter& out) const {
  out.write_u64(demonstration_inputs_.size());
  for (const DemonstrationInput& input : demonstration_inputs_) {
    out.write_string(input.spec);
    const DemonstrationRecord& record = input.record;
    out.write_string(record.planner);
    out.write_u64(record.planner_settings.size());
    for (const auto& [key, value] : record.planner_settings) {
      out.write_string(key);
      out.write_string(value);
    }
    out.write_string(record.planner_status);
    out.write_f64(record.planning_time_s);
    out.write_f64(record.time_limit_s);
    out.write_u64(record.planner_seed);
    out.write_u64(input.path.samples.size());
    for (const PathSample& sample : input.path.samples) {
      for (double value : {sample.t, sample.state.x, sample.state.y, sample.state.z, sample.state.psi,
                           sample.state.psi_dot, sample.tau}) {
        out.write_f64(value);
      }
    }
  }
  demonstration_buffer_->transitions().save(out);
  out.write_u32(curriculum_ ? 1u : 0u);
  if (curriculum_) curriculum_->save(out);
  // Which episodes started on the demonstration: unlike an exploring start
  // it cannot be drawn again, since it depends on where the curriculum was.
  out.write_u64(history_.curve.size());
  for (const CurveRow& row : history_.curve) out.write_u32(row.random_start ? 1u : 0u);
}

void TrainingRun::load_demonstrations(BinaryReader& in) {
  const std::uint64_t count = in.read_u64();
  if (count == 0 || count > 1000) in.fail("corrupt training state (demonstrations)");
  demonstration_inputs_.clear();
  for (std::uint64_t i = 0; i < count; ++i) {
    DemonstrationInput input;
    input.spec = in.read_string();
    DemonstrationRecord& record = input.record;
    record.planner = in.read_string();
    const std::uint64_t settings = in.read_u64();
    if (settings > 1000) in.fail("corrupt training state (demonstration planner settings)");
    for (std::uint64_t k = 0; k < settings; ++k) {
      std::string key = in.read_string();
      record.planner_settings[key] = in.read_string();
    }
    record.planner_status = in.read_string();
    record.planning_time_s = in.read_f64();
    record.time_limit_s = in.read_f64();
    record.planner_seed = in.read_u64();
    const std::uint64_t samples = in.read_u64();
    if (samples == 0 || samples > in.remaining() / (7 * sizeof(double))) {
      in.fail("corrupt training state (demonstration path)");
    }
    input.path.samples.resize(samples);
    for (PathSample& sample : input.path.samples) {
      for (double* value : {&sample.t, &sample.state.x, &sample.state.y, &sample.state.z, &sample.state.psi,
                            &sample.state.psi_dot, &sample.tau}) {
        *value = in.read_f64();
      }
    }
    demonstration_inputs_.push_back(std::move(input));
  }
  replay_demonstrations(/*fresh=*/false);
  demonstration_buffer_->transitions().load(in);
  const bool curriculum = in.read_u32() != 0;
  if (curriculum != (curriculum_ != nullptr)) in.fail("corrupt training state (curriculum)");
  if (curriculum_) curriculum_->load(in);
  if (in.read_u64() != history_.curve.size()) in.fail("corrupt training state (curriculum starts)");
  for (CurveRow& row : history_.curve) row.random_start = in.read_u32() != 0;
}

// What the run records of the trainer's settings: without demonstrations
// the demo_* ones are left out, so that such a run's training_state.bin and
// run.json are what they were before demonstrations existed.
SettingList TrainingRun::recorded_trainer_settings() const {
  SettingList recorded;
  for (const auto& [key, value] : trainer_settings_.values()) {
    if (!has_demonstrations() && is_demonstration_setting(key)) continue;
    if (is_unrecorded_default(key, value)) continue;  // as before it existed
    recorded.emplace_back(key, value);
  }
  return recorded;
}

void TrainingRun::build(const std::string& scene_yaml) {
  const Scene scene = parse_scene_yaml(scene_yaml, identity_.scene_source);
  // Training flies towards the (possibly smaller) square, among the
  // (possibly wider) cylinders of training_scene(), paid learner_scene()'s
  // reward; evaluations and the final path are scored in the scene itself.
  task_ = make_uav_task(scene, config_);
  eval_environment_ = std::make_unique<UavEnvironment>(scene);
  normalizer_ = ObservationNormalizer::for_scene(scene, config_.goal_features);
  scaling_ = ActionScaling::for_scene(scene);
  buffer_ = std::make_unique<ReplayBuffer>(config_.buffer_capacity, observation_size(),
                                           static_cast<int>(kActionSize));
  relabeller_ = std::make_unique<HindsightRelabeller>(parse_her_strategy(config_.her), config_.her_goals, *task_,
                                                      config_.her_goal_jitter);
  batch_ = Batch(observation_size(), static_cast<int>(kActionSize), agent_->batch_size());
  generators_.replay = make_generator(identity_.seed, RandomStream::kReplaySampling);
  generators_.her = make_generator(identity_.seed, RandomStream::kHindsightGoals);
  generators_.warmup = make_generator(identity_.seed, RandomStream::kWarmupActions);
}

PolicyInfo TrainingRun::policy_info() const {
  PolicyInfo info;
  info.agent_name = agent_name_;
  info.agent_settings = recorded_agent_settings();
  info.context = agent_->context();
  info.normalizer = normalizer_;
  info.action_scaling = scaling_;
  info.episode = history_.episode;
  return info;
}

SettingList TrainingRun::recorded_agent_settings() const { return rl::recorded_agent_settings(agent_->settings()); }

// --- Checkpoints (training_state.hpp) -------------------------------------

void TrainingRun::save_state() {
  identity_.trainer_settings = recorded_trainer_settings();
  // Without demonstrations no section at all: the file is what it was before they existed.
  std::function<void(BinaryWriter&)> demonstration_section;
  if (has_demonstrations()) demonstration_section = [this](BinaryWriter& out) { save_demonstrations(out); };
  save_training_state(file("training_state.bin"), identity_, policy_info(), *agent_, history_, wall_s(), generators_,
                      *buffer_, demonstration_section);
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

// --- One episode (Algorithm 1, lines 5-18) ------------------------------

// Resets the environment to the episode's own start and goal; with
// exploring starts, also draws the random start that replaces that start
// (the goal stays the one just drawn, so that a scene's goal range is kept).
std::optional<UavState> TrainingRun::reset_for_episode(int episode) {
  UavEnvironment& env = task_->uav();
  env.reset(derive_seed(identity_.seed, RandomStream::kEpisodeStarts) + static_cast<std::uint64_t>(episode));
  return draw_exploring_start(env.scene(), env.collision_world(), env.goal(), config_.exploring_starts,
                              derive_seed(identity_.seed, RandomStream::kExploringStarts), episode);
}

// Whether episode `episode` starts on the curriculum's demonstration, and
// at which of its states.
std::optional<int> TrainingRun::curriculum_start(int episode) const {
  if (!curriculum_) return std::nullopt;
  return curriculum_->start_for_episode(derive_seed(identity_.seed, RandomStream::kDemonstrationStarts), episode);
}

int TrainingRun::fly_and_store_episode() {
  UavEnvironment& env = task_->uav();
  const std::optional<UavState> explore = reset_for_episode(history_.episode);
  // A start on the demonstration replaces an exploring one: its state
  // towards the goal the demonstration flew to.
  const std::optional<int> demonstration_start = curriculum_start(history_.episode);
  UavState start = explore ? env.reset_to(*explore, env.goal()) : env.state();
  if (demonstration_start) {
    const EpisodeRecord& demo = demonstrations_[static_cast<std::size_t>(curriculum_demonstration_)].episode;
    const UavState on_line = demo.states[static_cast<std::size_t>(*demonstration_start)];
    const double share = jitter_share(on_line, demo.goal, config_.demo_start_jitter_ramp);
    start = env.reset_to(jitter_start(env.scene(), env.collision_world(), demo.goal, on_line,
                                      share * config_.demo_start_jitter, share * config_.demo_start_heading_jitter,
                                      derive_seed(identity_.seed, RandomStream::kDemonstrationStartJitter),
                                      history_.episode),
                         demo.goal);
  }
  EpisodeRecord record;
  record.goal = env.goal();
  record.states.push_back(start);
  CurveRow row;
  row.episode = history_.episode + 1;
  row.random_start = explore.has_value() || demonstration_start.has_value();
  row.episode_return = env.start_reward();  // R counts r(s_0, g) too
  row.collided = env.collision_world().collides(start);
  float observation[ObservationNormalizer::kMaxSize];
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
  // With a landing margin, the episode lands by the scene's own square: the
  // one every score uses, which it may have crossed before the smaller one.
  const bool trained_landing = row.success;
  if (config_.landing_margin > 0.0) {
    const LandingSquare& square = eval_environment_->scene().landing;
    row.success = std::any_of(record.states.begin(), record.states.end(),
                              [&](const UavState& s) { return in_landing_square(square, s, record.goal); });
  }
  // With an obstacle margin, a collision is one with the scene's own cylinders.
  if (config_.obstacle_margin > 0.0) {
    auto& world = eval_environment_->collision_world();
    row.collided = std::any_of(record.states.begin(), record.states.end(),
                               [&](const UavState& s) { return world.collides(s); });
  }
  // Store with the original goal and m hindsight goals (lines 10-18).
  relabeller_->store(task_->goal_episode(record), generators_.her, buffer_.get());
  // Landings move the curriculum, clean or not: NLopt's path grazes a
  // cylinder by millimetres, and from such states a sampled policy rarely
  // passes clean; the collision penalty teaches clearance, the curriculum
  // only has to teach the way to the landing square.
  if (demonstration_start) curriculum_->record(*demonstration_start, trained_landing);
  if (curriculum_ && !row.random_start) curriculum_->record_from_scene_start(trained_landing);
  row.wall_s = history_.wall_before_s + seconds_since(session_start_);
  history_.curve.push_back(row);
  ++history_.episode;
  // As many gradient steps as environment steps, warm-up steps excepted.
  return row.steps - warmup_steps_in_episode;
}

// Lines 19-24: the gradient steps. False when a loss stopped being finite.
bool TrainingRun::run_updates(int count) {
  const auto start = Clock::now();
  LossAverager episode_losses;
  bool finite = true;
  for (int i = 0; i < count && finite; ++i) {
    if (demonstration_buffer_) {
      demonstration_buffer_->sample(*buffer_, generators_.replay, &batch_);
    } else {
      buffer_->sample(generators_.replay, &batch_);
    }
    last_losses_ = agent_->update(batch_);
    ++history_.updates;
    episode_losses.add(last_losses_);
    finite = last_losses_.finite();
  }
  history_.update_s += seconds_since(start);
  history_.losses.push_back(episode_losses.row(history_.episode));
  if (!finite) {
    std::ostringstream what;
    what << "critic loss " << last_losses_.critic << ", actor loss " << last_losses_.actor << ", temperature loss "
         << last_losses_.temperature;
    divergence_ = what.str();
  }
  return finite;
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

void TrainingRun::write_outputs(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const {
  FileBatch batch;
  if (final_rollout) batch.add(file("path.csv"), path_csv(final_rollout->path));
  batch.add(file("curve.csv"), curve_csv(history_.curve, has_random_starts()));
  batch.add(file("evals.csv"), evals_csv(history_.evals));
  batch.add(file("losses.csv"), losses_csv(history_.losses));
  batch.add(file("run.json"), run_json(status, final_rollout));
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
  for (const DemonstrationInput& input : demonstration_inputs_) run.demonstrations.push_back(input.record);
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
  write_outputs(to_string(TrainStatus::kDiverged));
  result.episodes_done = history_.episode;
  return result;
}

TrainResult TrainingRun::stop_interrupted() {
  write_outputs(to_string(TrainStatus::kInterrupted));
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
  write_outputs(to_string(TrainStatus::kComplete), final_rollout);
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
  // Two trainers in one directory would overwrite each other's checkpoints.
  const DirectoryLock lock(out_dir_, ".train.lock", out_dir_, "training run");
  set_math_threads(request_.threads);
  session_start_ = Clock::now();
  session_first_episode_ = history_.episode;
  if (!request_.quiet) log_start();
  write_file_atomically(file("run.json"), run_json("running", std::nullopt));  // marks the directory as a run from the start

  while (history_.episode < identity_.target_episodes) {
    // Collect an episode; store its transitions with the original goal and
    // m hindsight goals (lines 5-18).
    const int updates = fly_and_store_episode();
    // Update every step (lines 19-24).
    if (!run_updates(updates)) return stop_diverged();
    // Evaluate every K episodes.
    if (history_.episode % config_.eval_every == 0) {
      evaluate();
      write_outputs("running");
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
  resolve_trainer_config(agent, settings);
}

TrainResult train(const TrainRequest& request) {
  // The environment's loop settings choose how it trains: updates after
  // every step (the MuJoCo tasks) or after every episode (the UAV scenes);
  // a resumed run is told by its state file.
  const bool every_step =
      request.resume ? peek_checkpoint_kind(training_state_file(request.out_dir)) == CheckpointKind::kLocomotionState
                     : find_environment(request.scene).loop.train_freq == LoopDefaults::Unit::kStep;
  if (every_step) return train_locomotion(request);
  if (request.steps != 0) throw InputError("--steps is for MuJoCo tasks (mujoco:TASK); a UAV scene trains for --episodes");
  TrainingRun run(request);
  return run.run();
}

void request_training_stop() { g_stop_requested = 1; }
void clear_training_stop() { g_stop_requested = 0; }
bool training_stop_requested() { return g_stop_requested != 0; }

}  // namespace uavbench::rl
