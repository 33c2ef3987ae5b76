#include "uavbench/rl/training/trainer.hpp"

#include <csignal>
#include <random>
#include <sstream>

#include "training_run.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/locomotion_trainer.hpp"

namespace uavbench::rl {

namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

}  // namespace

TrainingRun::TrainingRun(const TrainRequest& request) : OffPolicyLoop(request) {
  config_.declare(trainer_settings_);
  start_or_resume();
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
  pretrain_on_demonstrations();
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

void TrainingRun::begin_episode() {
  UavEnvironment& env = task_->uav();
  episode_ = Episode{};
  const std::optional<UavState> explore = reset_for_episode(history_.episode);
  // A start on the demonstration replaces an exploring one: its state
  // towards the goal the demonstration flew to.
  const std::optional<DemonstrationStart> demonstration_start = this->demonstration_start(history_.episode);
  UavState start = explore ? env.reset_to(*explore, env.goal()) : env.state();
  if (demonstration_start) {
    const EpisodeRecord& demo = demonstrations_[static_cast<std::size_t>(demonstration_start->demonstration)].episode;
    const UavState on_line = demo.states[static_cast<std::size_t>(demonstration_start->state)];
    const double share = jitter_share(on_line, demo.goal, config_.demo_start_jitter_ramp);
    start = env.reset_to(jitter_start(env.scene(), env.collision_world(), demo.goal, on_line,
                                      share * config_.demo_start_jitter, share * config_.demo_start_heading_jitter,
                                      derive_seed(identity_.seed, RandomStream::kDemonstrationStartJitter),
                                      history_.episode),
                         demo.goal);
  }
  episode_.explore = explore;
  episode_.demonstration_start = demonstration_start;
  EpisodeRecord& record = episode_.record;
  record.goal = env.goal();
  record.states.push_back(start);
  CurveRow& row = episode_.row;
  row.episode = history_.episode + 1;
  row.random_start = explore.has_value() || demonstration_start.has_value();
  row.episode_return = env.start_reward();  // R counts r(s_0, g) too
  row.collided = env.collision_world().collides(start);
}

// One step of the episode (Algorithm 1, lines 6-8); its end stores it.
bool TrainingRun::step_and_store() {
  UavEnvironment& env = task_->uav();
  float action = 0.0f;
  if (history_.total_steps < static_cast<std::uint64_t>(config_.warmup_steps)) {
    random_actions(&action, 1);  // warm-up: uniformly random torques
    ++episode_.warmup_steps;
  } else {
    float observation[ObservationNormalizer::kMaxSize];
    normalizer_.apply(make_observation(env.state(), env.goal()), observation);
    agent_->act(observation, /*deterministic=*/false, &action);  // a_t ~ pi(.|s_t, g)
  }
  const StepResult step = env.step(scaling_.torque(action));
  ++history_.total_steps;
  episode_.record.actions.push_back(action);
  episode_.record.states.push_back(step.state);
  CurveRow& row = episode_.row;
  row.episode_return += step.reward;
  row.collided = row.collided || step.collision;
  if (!step.done) return false;
  row.success = step.success;
  end_episode();
  return true;
}

void TrainingRun::end_episode() {
  const EpisodeRecord& record = episode_.record;
  CurveRow& row = episode_.row;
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
  if (episode_.demonstration_start) curriculum_->record(episode_.demonstration_start->curriculum_index, trained_landing);
  if (curriculum_ && !row.random_start) curriculum_->record_from_scene_start(trained_landing);
  ask_teacher(record, row);
  row.wall_s = history_.wall_before_s + seconds_since(session_start_);
  history_.curve.push_back(row);
  ++history_.episode;
  // As many gradient steps as environment steps, warm-up steps excepted.
  episode_.updates = row.steps - episode_.warmup_steps;
}

// Lines 19-24 draw from the replay buffer, or with demonstrations from both buffers.
void TrainingRun::sample_batch() {
  if (demonstration_buffer_) {
    demonstration_buffer_->sample(*buffer_, generators_.replay, &batch_);
  } else {
    buffer_->sample(generators_.replay, &batch_);
  }
}

void TrainingRun::record_updates(int count, double seconds, const LossAverager& losses) {
  history_.updates += static_cast<std::uint64_t>(count);
  history_.update_s += seconds;
  history_.losses.push_back(losses.row(history_.episode));
}

void TrainingRun::evaluate() {
  const PolicyRollout rollout = rollout_policy(*agent_, normalizer_, scaling_, *eval_environment_);
  history_.evals.push_back({history_.episode, rollout.total_return, rollout.success, rollout.steps, rollout.collided});
  // A standard deterministic path flips between landing and missing from one
  // evaluation to the next, so the best one evaluated is kept apart.
  if (rollout.total_return > history_.best_return) {
    history_.best_return = rollout.total_return;
    history_.best_episode = history_.episode;
    save_policy_file(file(kTrainBestFile), policy_info(), *agent_);
  }
}

// --- How a run ends ---------------------------------------------------------

// The tables end where the kept checkpoint does.
TrainResult TrainingRun::stop_diverged() {
  TrainResult result;
  result.status = TrainStatus::kDiverged;
  result.message = "training diverged at episode " + std::to_string(history_.episode) + " (" + divergence_ + "); " +
                   (checkpoint_saved_ ? "the last good checkpoint is " + file(kTrainPolicyFile) + " (episode " +
                                            std::to_string(checkpoint_episode_) + ")"
                                      : std::string("no checkpoint had been saved yet"));
  history_.episode = checkpoint_episode_;
  history_.curve.resize(static_cast<std::size_t>(history_.episode));
  while (!history_.evals.empty() && history_.evals.back().episode > history_.episode) history_.evals.pop_back();
  write_outputs(to_string(TrainStatus::kDiverged));
  result.episodes_done = history_.episode;
  return result;
}

// The final policy, its deterministic path, and the tables.
TrainResult TrainingRun::finish() {
  save_state();
  save_policy_file(file(kTrainPolicyFile), policy_info(), *agent_);
  if (history_.best_episode < 0) save_policy_file(file(kTrainBestFile), policy_info(), *agent_);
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
