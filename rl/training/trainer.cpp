#include "uavbench/rl/training/trainer.hpp"

#include <csignal>
#include <random>
#include <sstream>

#include "training_run.hpp"
#include "uavbench/rl/training/environment_registry.hpp"

// TrainingRun (training_run.hpp): how a run is made, afresh or from its
// training state, and train().

namespace uavbench::rl {

namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

// How the run in `request` trains: a fresh one as its scene's registry
// entry says, a resumed one as its training state was written.
LoopDefaults loop_of(const TrainRequest& request) {
  if (!request.resume) return find_environment(request.scene).loop;
  if (peek_checkpoint_kind(training_state_file(request.out_dir)) == CheckpointKind::kLocomotionState) {
    return {LoopDefaults::Unit::kStep, LoopDefaults::Unit::kStep};
  }
  return {};
}

}  // namespace

TrainingRun::TrainingRun(const TrainRequest& request) : OffPolicyLoop(request), loop_(loop_of(request)) {
  config_.declare(trainer_settings_, loop_.budget);
  start_or_resume();
}

void TrainingRun::start_fresh() {
  const EnvironmentEntry& environment = find_environment(request_.scene);
  capabilities_ = environment.capabilities;
  if (counted_in_steps()) {
    if (request_.episodes != 0) {
      throw InputError("--episodes is for scenes counted in episodes (the UAV scenes); " + request_.scene +
                       " trains for --steps");
    }
    if (request_.steps == 0) throw InputError("--steps must be a positive number of environment steps");
  } else {
    if (request_.steps != 0) {
      throw InputError("--steps is for scenes counted in steps (mujoco:TASK); " + request_.scene +
                       " trains for --episodes");
    }
    if (request_.episodes <= 0) throw InputError("--episodes must be a positive number");
  }
  if (!request_.demonstrations.empty() && !capabilities_.flyable_scene) {
    throw InputError("--demonstrations are paths of a UAV scene, not of " + request_.scene);
  }
  const AgentRegistry::Entry& entry = AgentRegistry::instance().find(request_.agent);
  agent_name_ = entry.name;
  identity_.scene_source = request_.scene;
  // A UAV scene is kept resolved, so that a resumed run flies the same one.
  if (capabilities_.flyable_scene) identity_.scene_yaml = scene_to_yaml(load_scene(request_.scene));
  identity_.seed = request_.seed;
  identity_.target_episodes = request_.episodes;
  identity_.target_steps = request_.steps;
  agent_ = entry.make();
  apply_settings(entry.defaults);
  apply_settings(request_.settings);
  build();
  agent_->setup({observation_size(), action_size(), identity_.seed});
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

void TrainingRun::build() {
  if (capabilities_.flyable_scene) {
    const Scene scene = parse_scene_yaml(identity_.scene_yaml, identity_.scene_source);
    // Training flies towards the (possibly smaller) square, among the
    // (possibly wider) cylinders of training_scene(), paid learner_scene()'s
    // reward; evaluations and the final path are scored in the scene itself.
    std::unique_ptr<UavTask> task = make_uav_task(scene, config_);
    task_ = task.get();
    environment_ = std::move(task);
    eval_scene_ = std::make_unique<UavEnvironment>(scene);
  } else {
    const EnvironmentEntry& entry = find_environment(identity_.scene_source);
    environment_ = entry.make(identity_.scene_source, trainer_settings_.values());
    evaluation_environment_ = entry.make(identity_.scene_source, trainer_settings_.values());
  }
  const std::vector<std::string> info = environment_->info_names();
  const auto velocity = std::find(info.begin(), info.end(), "forward_velocity");
  velocity_info_ = velocity == info.end() ? -1 : static_cast<int>(velocity - info.begin());
  buffer_ = std::make_unique<ReplayBuffer>(config_.buffer_capacity, observation_size(), action_size());
  if (const GoalEnvironment* goals = environment_->goals()) {
    relabeller_ = std::make_unique<HindsightRelabeller>(parse_her_strategy(config_.her), config_.her_goals, *goals,
                                                        config_.her_goal_jitter);
    goal_.resize(static_cast<std::size_t>(goals->goal_size()));
    draws_goals_ = goals->draw_training_goal(0, goal_.data());
  }
  batch_ = Batch(observation_size(), action_size(), agent_->batch_size());
  generators_.replay = make_generator(identity_.seed, RandomStream::kReplaySampling);
  generators_.her = make_generator(identity_.seed, RandomStream::kHindsightGoals);
  generators_.warmup = make_generator(identity_.seed, RandomStream::kWarmupActions);
  observation_.resize(static_cast<std::size_t>(observation_size()));
  next_observation_.resize(observation_.size());
  action_.resize(static_cast<std::size_t>(action_size()));
  info_.resize(static_cast<std::size_t>(environment_->info_size()));
}

void TrainingRun::resume_from(const std::string& state_file) {
  TrainingStateReader state(state_file);
  identity_ = state.read_identity();
  capabilities_ = find_environment(identity_.scene_source).capabilities;
  for (const auto& [key, value] : identity_.trainer_settings) trainer_settings_.set(key, value, "train");
  LoadedPolicy policy = state.read_policy();
  agent_name_ = policy.info.agent_name;
  agent_ = std::move(policy.agent);
  check_resume_matches(request_, {agent_name_, identity_.scene_source, identity_.seed});
  if (counted_in_steps()) {
    if (request_.episodes != 0) {
      throw InputError("--episodes is for scenes counted in episodes; " + identity_.scene_source +
                       " resumes to --steps");
    }
    if (request_.steps > 0) identity_.target_steps = request_.steps;
  } else {
    if (request_.steps != 0) {
      throw InputError("--steps is for scenes counted in steps (mujoco:TASK); " + identity_.scene_source +
                       " resumes to --episodes");
    }
    if (request_.episodes > 0) identity_.target_episodes = request_.episodes;
  }
  build();
  state.read_history(&history_, &generators_);
  state.read_buffer(buffer_.get());
  // Exploring starts are not stored (the format predates them): drawn again,
  // as they were then. Starts on a demonstration are in its section.
  if (task_) {
    for (CurveRow& row : history_.curve) {
      row.random_start = config_.exploring_starts > 0.0 && reset_for_episode(row.episode - 1).has_value();
    }
  }
  if (state.has_demonstration_section()) load_demonstrations(state.demonstration_section());
  state.finish();
  checkpoint_episode_ = history_.episode;
  checkpoint_steps_ = history_.env_steps;
  checkpoint_saved_ = true;
  if (!counted_in_steps()) {
    check_resume_target(identity_.target_episodes, history_.episode);
  } else if (identity_.target_steps < history_.env_steps) {
    throw InputError("cannot resume to " + std::to_string(identity_.target_steps) + " steps: the run already has " +
                     std::to_string(history_.env_steps));
  }
}

void check_training_settings(const std::string& agent, const SettingList& settings) {
  resolve_trainer_config(agent, settings);
}

TrainResult train(const TrainRequest& request) {
  TrainingRun run(request);
  return run.run();
}

void request_training_stop() { g_stop_requested = 1; }
void clear_training_stop() { g_stop_requested = 0; }
bool training_stop_requested() { return g_stop_requested != 0; }

}  // namespace uavbench::rl
