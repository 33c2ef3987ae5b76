#include "uavbench/rl/trainer.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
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

namespace uavbench::rl {

namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct CurveRow {
  int episode = 0;
  int steps = 0;
  double episode_return = 0.0;
  bool success = false;
  bool collided = false;
  bool random_start = false;  // exploring starts: not from the scene's start
  double wall_s = 0.0;
};

struct EvalRow {
  int episode = 0;
  double episode_return = 0.0;
  bool success = false;
  int steps = 0;
  // Whether the path hit an obstacle; unknown for rows resumed from a
  // training state saved before evaluations recorded it.
  std::optional<bool> collided;
};

// Bits of an evaluation row's flags in the training state. Older states
// wrote 0 or 1 (success only), so "collided" is only read when marked known.
constexpr std::uint32_t kEvalLanded = 1u, kEvalCollided = 2u, kEvalCollisionKnown = 4u;

// A setting goes to the training loop when it declares the key, else to
// the agent; an unknown key lists every known one.
void apply_training_settings(Settings& trainer, Settings& agent, const std::string& agent_name, const SettingList& settings) {
  for (const auto& [key, value] : settings) {
    if (trainer.has(key)) {
      trainer.set(key, value, "train");
    } else if (agent.has(key)) {
      agent.set(key, value, agent_name);
    } else {
      std::string known;
      for (const auto& [name, v] : trainer.values()) known += (known.empty() ? "" : ", ") + name;
      for (const auto& [name, v] : agent.values()) known += ", " + name;
      throw InputError("unknown setting '" + key + "' for agent " + agent_name + " (known: " + known + ")");
    }
  }
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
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
  PolicyInfo policy_info() const;
  void save_training_state() const;
  void write_tables() const;
  // `status`: to_string(TrainStatus), or "running" while training.
  void write_run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const;
  void print_progress(double wall_s) const;
  std::string file(const std::string& name) const { return (std::filesystem::path(out_dir_) / name).string(); }

  TrainRequest request_;
  std::string out_dir_;
  int target_episodes_ = 0;

  // What the run is: names, settings, scene.
  std::string agent_name_;
  std::string scene_source_;
  std::string scene_yaml_;
  std::uint64_t seed_ = 0;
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
  std::mt19937_64 replay_rng_, her_rng_, warmup_rng_;

  // Progress, saved with the training state.
  int episode_ = 0;
  std::uint64_t total_steps_ = 0;
  std::uint64_t updates_ = 0;
  double wall_before_s_ = 0.0;  // wall time of earlier sessions of a resumed run
  double update_s_ = 0.0;
  double best_return_ = -INFINITY;
  int best_episode_ = -1;
  std::vector<CurveRow> curve_;
  std::vector<EvalRow> evals_;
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
  const std::string state_file = file("training_state.bin");
  if (request.resume) {
    if (!std::filesystem::exists(state_file)) {
      throw InputError("cannot resume: " + state_file + " does not exist (start the run without --resume)");
    }
    resume_from(state_file);
  } else {
    if (std::filesystem::exists(state_file) || std::filesystem::exists(file("run.json"))) {
      throw InputError(out_dir_ + " already holds a run; use --resume " + out_dir_ + " to continue it, or another --out");
    }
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
  scene_source_ = request_.scene;
  const Scene scene = load_scene(request_.scene);
  scene_yaml_ = scene_to_yaml(scene);
  seed_ = request_.seed;
  target_episodes_ = request_.episodes;
  agent_ = entry.make();
  apply_settings(entry.defaults);
  apply_settings(request_.settings);
  agent_->setup({static_cast<int>(kObservationSize), static_cast<int>(kActionSize), seed_});
  build(scene_yaml_);
}

void TrainingRun::build(const std::string& scene_yaml) {
  const Scene scene = parse_scene_yaml(scene_yaml, scene_source_);
  environment_ = std::make_unique<UavEnvironment>(scene);
  eval_environment_ = std::make_unique<UavEnvironment>(scene);
  normalizer_ = ObservationNormalizer::for_scene(scene);
  scaling_ = ActionScaling::for_scene(scene);
  buffer_ = std::make_unique<ReplayBuffer>(config_.buffer_capacity, static_cast<int>(kObservationSize),
                                           static_cast<int>(kActionSize));
  relabeller_ = std::make_unique<HindsightRelabeller>(parse_her_strategy(config_.her), config_.her_goals,
                                                      *environment_, normalizer_);
  batch_ = Batch(static_cast<int>(kObservationSize), static_cast<int>(kActionSize), agent_->batch_size());
  replay_rng_ = make_generator(seed_, RandomStream::kReplaySampling);
  her_rng_ = make_generator(seed_, RandomStream::kHindsightGoals);
  warmup_rng_ = make_generator(seed_, RandomStream::kWarmupActions);
}

PolicyInfo TrainingRun::policy_info() const {
  PolicyInfo info;
  info.agent_name = agent_name_;
  info.agent_settings = agent_->settings().values();
  info.context = agent_->context();
  info.normalizer = normalizer_;
  info.action_scaling = scaling_;
  info.episode = episode_;
  return info;
}

// --- Training state (training_state.bin) --------------------------------

void TrainingRun::save_training_state() const {
  BinaryWriter out;
  out.write_string(scene_source_);
  out.write_string(scene_yaml_);
  out.write_u64(seed_);
  out.write_u64(static_cast<std::uint64_t>(target_episodes_));
  const auto trainer_values = trainer_settings_.values();
  out.write_u64(trainer_values.size());
  for (const auto& [key, value] : trainer_values) {
    out.write_string(key);
    out.write_string(value);
  }
  write_policy(out, policy_info(), *agent_);
  out.write_u64(static_cast<std::uint64_t>(episode_));
  out.write_u64(total_steps_);
  out.write_u64(updates_);
  out.write_f64(wall_before_s_ + seconds_since(session_start_));
  out.write_f64(update_s_);
  out.write_f64(best_return_);
  out.write_u64(static_cast<std::uint64_t>(best_episode_ + 1));
  save_generator(out, replay_rng_);
  save_generator(out, her_rng_);
  save_generator(out, warmup_rng_);
  out.write_u64(curve_.size());
  for (const CurveRow& row : curve_) {
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    out.write_u64(static_cast<std::uint64_t>(row.steps));
    out.write_f64(row.episode_return);
    out.write_u32((row.success ? 1u : 0u) | (row.collided ? 2u : 0u));
    out.write_f64(row.wall_s);
  }
  out.write_u64(evals_.size());
  for (const EvalRow& row : evals_) {
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    out.write_f64(row.episode_return);
    out.write_u32((row.success ? kEvalLanded : 0u) |
                  (row.collided ? kEvalCollisionKnown | (*row.collided ? kEvalCollided : 0u) : 0u));
    out.write_u64(static_cast<std::uint64_t>(row.steps));
  }
  buffer_->save(out);
  write_file_atomically(file("training_state.bin"), encode_checkpoint(CheckpointKind::kTrainingState, out.bytes()));
}

void TrainingRun::resume_from(const std::string& state_file) {
  const std::string payload = decode_checkpoint(read_file(state_file), CheckpointKind::kTrainingState, state_file);
  BinaryReader in(payload, state_file);
  scene_source_ = in.read_string();
  scene_yaml_ = in.read_string();
  seed_ = in.read_u64();
  target_episodes_ = static_cast<int>(in.read_u64());
  SettingList trainer_values;
  const std::uint64_t count = in.read_u64();
  if (count > 1000) in.fail("corrupt trainer settings");
  for (std::uint64_t i = 0; i < count; ++i) {
    std::string key = in.read_string();
    std::string value = in.read_string();
    trainer_values.emplace_back(std::move(key), std::move(value));
  }
  for (const auto& [key, value] : trainer_values) trainer_settings_.set(key, value, "train");
  LoadedPolicy policy = read_policy(in);
  agent_name_ = policy.info.agent_name;
  agent_ = std::move(policy.agent);
  if (!request_.agent.empty() && request_.agent != agent_name_) {
    throw InputError("cannot resume: " + out_dir_ + " is a " + agent_name_ + " run, not " + request_.agent);
  }
  if (!request_.scene.empty() && request_.scene != scene_source_) {
    throw InputError("cannot resume: " + out_dir_ + " was trained on scene " + scene_source_ + ", not " +
                     request_.scene);
  }
  if (request_.seed_given && request_.seed != seed_) {
    throw InputError("cannot resume: " + out_dir_ + " has seed " + std::to_string(seed_) + ", not " +
                     std::to_string(request_.seed));
  }
  if (!request_.settings.empty()) {
    throw InputError("cannot resume with --set/--config: a resumed run keeps the settings it started with");
  }
  if (request_.episodes > 0) target_episodes_ = request_.episodes;
  build(scene_yaml_);
  episode_ = static_cast<int>(in.read_u64());
  total_steps_ = in.read_u64();
  updates_ = in.read_u64();
  wall_before_s_ = in.read_f64();
  update_s_ = in.read_f64();
  best_return_ = in.read_f64();
  best_episode_ = static_cast<int>(in.read_u64()) - 1;
  load_generator(in, &replay_rng_);
  load_generator(in, &her_rng_);
  load_generator(in, &warmup_rng_);
  const std::uint64_t rows = in.read_u64();
  if (rows != static_cast<std::uint64_t>(episode_)) in.fail("corrupt training state (curve length)");
  for (std::uint64_t i = 0; i < rows; ++i) {
    CurveRow row;
    row.episode = static_cast<int>(in.read_u64());
    row.steps = static_cast<int>(in.read_u64());
    row.episode_return = in.read_f64();
    const std::uint32_t flags = in.read_u32();
    row.success = flags & 1u;
    row.collided = flags & 2u;
    row.wall_s = in.read_f64();
    // Not stored (the format predates it): drawn again, as it was then.
    row.random_start = config_.exploring_starts > 0.0 && reset_for_episode(row.episode - 1).has_value();
    curve_.push_back(row);
  }
  const std::uint64_t eval_rows = in.read_u64();
  if (eval_rows > rows + 1) in.fail("corrupt training state (evaluations)");
  for (std::uint64_t i = 0; i < eval_rows; ++i) {
    EvalRow row;
    row.episode = static_cast<int>(in.read_u64());
    row.episode_return = in.read_f64();
    const std::uint32_t flags = in.read_u32();
    row.success = flags & kEvalLanded;
    if (flags & kEvalCollisionKnown) row.collided = (flags & kEvalCollided) != 0;
    row.steps = static_cast<int>(in.read_u64());
    evals_.push_back(row);
  }
  buffer_->load(in);
  if (in.remaining() != 0) in.fail("corrupt training state (unread bytes)");
  checkpoint_episode_ = episode_;
  checkpoint_saved_ = true;
  if (target_episodes_ < episode_) {
    throw InputError("cannot resume to " + std::to_string(target_episodes_) + " episodes: the run already has " +
                     std::to_string(episode_));
  }
}

// --- One episode (Algorithm 1, lines 5-18) ------------------------------

// Resets the environment to the episode's own start and goal; with
// exploring starts, also draws the random start that replaces that start
// (the goal stays the one just drawn, so that a scene's goal range is kept).
std::optional<UavState> TrainingRun::reset_for_episode(int episode) {
  UavEnvironment& env = *environment_;
  env.reset(derive_seed(seed_, RandomStream::kEpisodeStarts) + static_cast<std::uint64_t>(episode));
  return draw_exploring_start(env.scene(), env.collision_world(), env.goal(), config_.exploring_starts,
                              derive_seed(seed_, RandomStream::kExploringStarts), episode);
}

int TrainingRun::fly_and_store_episode() {
  UavEnvironment& env = *environment_;
  const std::optional<UavState> explore = reset_for_episode(episode_);
  const UavState start = explore ? env.reset_to(*explore, env.goal()) : env.state();
  EpisodeRecord record;
  record.goal = env.goal();
  record.states.push_back(start);
  CurveRow row;
  row.episode = episode_ + 1;
  row.random_start = explore.has_value();
  row.episode_return = env.start_reward();  // R counts r(s_0, g) too
  row.collided = env.collision_world().collides(start);
  float observation[kObservationSize];
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  int warmup_steps_in_episode = 0;
  for (;;) {
    float action = 0.0f;
    if (total_steps_ < static_cast<std::uint64_t>(config_.warmup_steps)) {
      action = uniform(warmup_rng_);  // warm-up: uniformly random torques
      ++warmup_steps_in_episode;
    } else {
      normalizer_.apply(make_observation(env.state(), env.goal()), observation);
      agent_->act(observation, /*deterministic=*/false, &action);  // a_t ~ pi(.|s_t, g)
    }
    const StepResult step = env.step(scaling_.torque(action));
    ++total_steps_;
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
  relabeller_->store(record, her_rng_, buffer_.get());
  row.wall_s = wall_before_s_ + seconds_since(session_start_);
  curve_.push_back(row);
  ++episode_;
  // As many gradient steps as environment steps, warm-up steps excepted.
  return row.steps - warmup_steps_in_episode;
}

// Lines 19-24: the gradient steps. False when a loss stopped being finite.
bool TrainingRun::run_updates(int count) {
  const auto start = Clock::now();
  for (int i = 0; i < count; ++i) {
    buffer_->sample(replay_rng_, &batch_);
    last_losses_ = agent_->update(batch_);
    ++updates_;
    if (!last_losses_.finite()) {
      std::ostringstream what;
      what << "critic loss " << last_losses_.critic << ", actor loss " << last_losses_.actor << ", temperature loss "
           << last_losses_.temperature;
      divergence_ = what.str();
      update_s_ += seconds_since(start);
      return false;
    }
  }
  update_s_ += seconds_since(start);
  return true;
}

void TrainingRun::evaluate() {
  const PolicyRollout rollout = rollout_policy(*agent_, normalizer_, scaling_, *eval_environment_);
  evals_.push_back({episode_, rollout.total_return, rollout.success, rollout.steps, rollout.collided});
  // A standard deterministic path flips between landing and missing from one
  // evaluation to the next, so the best one evaluated is kept apart.
  if (rollout.total_return > best_return_) {
    best_return_ = rollout.total_return;
    best_episode_ = episode_;
    save_policy_file(file("best.bin"), policy_info(), *agent_);
  }
}

// --- Outputs --------------------------------------------------------------

void TrainingRun::write_tables() const {
  // With exploring starts, a last column tells their episodes from those
  // flown from the scene's start (the ones comparable with the paper's).
  const bool explores = config_.exploring_starts > 0.0;
  std::string curve = std::string("episode,steps,return,success,collided,") + (explores ? "random_start," : "") + "wall_s\n";
  for (const CurveRow& row : curve_) {
    curve += std::to_string(row.episode) + "," + std::to_string(row.steps) + "," + format_double(row.episode_return) +
             "," + (row.success ? "1" : "0") + "," + (row.collided ? "1" : "0") + ",";
    if (explores) curve += row.random_start ? "1," : "0,";
    curve += format_double(row.wall_s) + "\n";
  }
  write_file_atomically(file("curve.csv"), curve);
  std::string evals = "episode,return,success,steps,collided\n";
  for (const EvalRow& row : evals_) {
    evals += std::to_string(row.episode) + "," + format_double(row.episode_return) + "," + (row.success ? "1" : "0") +
             "," + std::to_string(row.steps) + "," + (row.collided ? (*row.collided ? "1" : "0") : "") + "\n";
  }
  write_file_atomically(file("evals.csv"), evals);
}

void TrainingRun::write_run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const {
  using nlohmann::json;
  json config = json::object();
  for (const auto& [key, value] : trainer_settings_.values()) config[key] = value;
  for (const auto& [key, value] : agent_->settings().values()) config[key] = value;
  int successes = 0;
  for (const CurveRow& row : curve_) successes += row.success ? 1 : 0;
  int landed_last10 = 0;
  for (std::size_t i = evals_.size() > 10 ? evals_.size() - 10 : 0; i < evals_.size(); ++i) {
    landed_last10 += evals_[i].success ? 1 : 0;
  }
  const double wall = wall_before_s_ + seconds_since(session_start_);
  json run = {
      {"command", "train"},
      {"command_line", request_.command_line},
      {"status", status},
      {"agent", agent_name_},
      {"scene", scene_source_},
      {"seed", seed_},
      {"episodes", target_episodes_},
      {"episodes_done", episode_},
      {"threads", request_.threads},
      {"config", config},
      {"versions",
       {{"uavbench", "0.1.0"},
        {"eigen", eigen_version()},
        {"math_backend", math_backend()},
        {"compiler", std::string("GCC ") + __VERSION__},
        {"checkpoint_format", kCheckpointFormatVersion}}},
      {"timings",
       {{"wall_s", wall},
        {"update_s", update_s_},
        {"updates", updates_},
        {"env_steps", total_steps_},
        {"update_ms_mean", updates_ ? 1e3 * update_s_ / static_cast<double>(updates_) : 0.0}}},
      {"results",
       {{"training_successes", successes},
        {"evaluations", evals_.size()},
        {"evals_landed_last10", landed_last10},
        {"best_eval_return", best_episode_ >= 0 ? json(best_return_) : json(nullptr)},
        {"best_eval_episode", best_episode_}}},
  };
  if (final_rollout) {
    run["results"]["final_return"] = final_rollout->total_return;
    run["results"]["final_success"] = final_rollout->success;
    run["results"]["final_steps"] = final_rollout->steps;
    run["results"]["final_collided"] = final_rollout->collided;
  }
  if (!divergence_.empty()) run["divergence"] = divergence_;
  write_file_atomically(file("run.json"), run.dump(2) + "\n");
}

void TrainingRun::print_progress(double wall_s) const {
  int recent_successes = 0;
  const std::size_t window = std::min<std::size_t>(100, curve_.size());
  for (std::size_t i = curve_.size() - window; i < curve_.size(); ++i) recent_successes += curve_[i].success;
  const double session_s = std::max(1e-9, seconds_since(session_start_));
  const double episodes_per_s = (episode_ - session_first_episode_) / session_s;
  const double eta = episodes_per_s > 0 ? (target_episodes_ - episode_) / episodes_per_s : 0.0;
  char line[320];
  std::snprintf(line, sizeof line,
                "train %s %s seed %llu | episode %d/%d | return %.2f | success %.0f%% (last %zu) | %s | "
                "%.0f steps/s | alpha %.3g | %s elapsed, ETA %s",
                agent_name_.c_str(), scene_source_.c_str(), static_cast<unsigned long long>(seed_), episode_,
                target_episodes_, curve_.back().episode_return, 100.0 * recent_successes / std::max<std::size_t>(window, 1),
                window,
                evals_.empty() ? "no eval yet"
                               : (std::string("eval ") + (evals_.back().success ? "lands" : "misses")).c_str(),
                static_cast<double>(total_steps_) / std::max(1e-9, wall_s), last_losses_.alpha,
                format_duration(wall_s).c_str(), format_duration(eta).c_str());
  std::cerr << line << std::endl;
}

TrainResult TrainingRun::run() {
  create_output_directory(out_dir_, "--out");
  set_math_threads(request_.threads);
  session_start_ = Clock::now();
  session_first_episode_ = episode_;
  if (!request_.quiet) {
    std::cerr << "train: agent " << agent_name_ << ", scene " << scene_source_ << ", seed " << seed_ << ", episodes "
              << episode_ << " -> " << target_episodes_ << ", " << request_.threads << " math thread(s), backend "
              << math_backend() << ", out " << out_dir_ << "\n  settings:";
    for (const auto& [key, value] : trainer_settings_.values()) std::cerr << ' ' << key << '=' << value;
    for (const auto& [key, value] : agent_->settings().values()) std::cerr << ' ' << key << '=' << value;
    std::cerr << std::endl;
  }
  write_run_json("running", std::nullopt);  // marks the directory as a run from the start

  TrainResult result;
  while (episode_ < target_episodes_) {
    const int updates = fly_and_store_episode();
    if (!run_updates(updates)) {
      result.status = TrainStatus::kDiverged;
      result.message = "training diverged at episode " + std::to_string(episode_) + " (" + divergence_ + "); " +
                       (checkpoint_saved_ ? "the last good checkpoint is " + file("policy.bin") + " (episode " +
                                                std::to_string(checkpoint_episode_) + ")"
                                          : std::string("no checkpoint had been saved yet"));
      episode_ = checkpoint_episode_;  // the tables end where the kept checkpoint does
      curve_.resize(static_cast<std::size_t>(episode_));
      while (!evals_.empty() && evals_.back().episode > episode_) evals_.pop_back();
      write_tables();
      write_run_json(to_string(TrainStatus::kDiverged), std::nullopt);
      result.episodes_done = episode_;
      return result;
    }
    if (episode_ % config_.eval_every == 0) {
      evaluate();
      write_tables();
      write_run_json("running", std::nullopt);
    }
    const double wall = wall_before_s_ + seconds_since(session_start_);
    if (!request_.quiet && (episode_ % config_.progress_every == 0 || episode_ == target_episodes_)) {
      print_progress(wall);
    }
    const bool stop = g_stop_requested != 0;
    if (stop || episode_ % config_.checkpoint_every == 0) {
      save_training_state();
      save_policy_file(file("policy.bin"), policy_info(), *agent_);
      checkpoint_episode_ = episode_;
      checkpoint_saved_ = true;
    }
    if (stop && episode_ < target_episodes_) {
      write_tables();
      write_run_json(to_string(TrainStatus::kInterrupted), std::nullopt);
      result.status = TrainStatus::kInterrupted;
      result.episodes_done = episode_;
      result.message = "stopped at episode " + std::to_string(episode_) + " after saving a checkpoint; continue with: uavbench train --resume " + out_dir_;
      return result;
    }
  }

  // The final policy, its deterministic path, and the tables.
  save_training_state();
  save_policy_file(file("policy.bin"), policy_info(), *agent_);
  if (best_episode_ < 0) save_policy_file(file("best.bin"), policy_info(), *agent_);
  const PolicyRollout final_rollout = rollout_policy(*agent_, normalizer_, scaling_, *eval_environment_);
  write_path_csv(final_rollout.path, file("path.csv"));
  write_tables();
  write_run_json(to_string(TrainStatus::kComplete), final_rollout);
  result.status = TrainStatus::kComplete;
  result.episodes_done = episode_;
  for (const CurveRow& row : curve_) result.training_successes += row.success ? 1 : 0;
  result.final_return = final_rollout.total_return;
  result.final_success = final_rollout.success;
  return result;
}

}  // namespace

void TrainerConfig::declare(Settings& s) {
  s.declare("warmup_steps", &warmup_steps, "uniformly random actions before the policy acts and learns", 0,
            100000000);
  s.declare("eval_every", &eval_every, "K: episodes between deterministic evaluations (evals.csv, best.bin)", 1,
            1000000);
  s.declare("checkpoint_every", &checkpoint_every, "episodes between resumable checkpoints", 1, 1000000);
  s.declare("her", &her, "hindsight relabelling strategy (none: plain replay; episode: the paper's)",
            {"none", "episode", "future", "final"});
  s.declare("her_goals", &her_goals, "m: relabelled copies per transition (Table II: 4)", 0, 64);
  s.declare("buffer_capacity", &buffer_capacity, "replay buffer capacity (Table II: 1e6)", 1, 100000000);
  s.declare("progress_every", &progress_every, "episodes between progress lines", 1, 1000000);
  s.declare("exploring_starts", &exploring_starts,
            "fraction of episodes started at a random obstacle-free (x, y, heading); evaluations keep the scene's start",
            0.0, 1.0);
}

std::string to_string(TrainStatus status) {
  switch (status) {
    case TrainStatus::kComplete: return "complete";
    case TrainStatus::kInterrupted: return "interrupted";
    case TrainStatus::kDiverged: return "diverged";
  }
  return "complete";
}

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
