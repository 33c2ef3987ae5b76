#include "uavbench/rl/training/uav_task.hpp"

#include <memory>
#include <stdexcept>

#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {

UavTask::UavTask(Scene scene, const ObservationNormalizer& normalizer, const ActionScaling& scaling)
    : environment_(std::move(scene)), normalizer_(normalizer), scaling_(scaling) {}

void UavTask::write_state(const UavState& state, double* out) {
  const auto values = state.to_array();
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = values[i];
}

UavState UavTask::read_state(const double* values) { return {values[0], values[1], values[2], values[3], values[4]}; }

void UavTask::reset(std::uint64_t seed, float* observation) {
  environment_.reset(seed);
  normalizer_.apply(make_observation(environment_.state(), environment_.goal()), observation);
}

EnvironmentStep UavTask::step(const float* action, float* observation, double* info) {
  const StepResult result = environment_.step(scaling_.torque(action[0]));
  normalizer_.apply(make_observation(result.state, environment_.goal()), observation);
  write_state(result.state, info);
  info[kInfoSuccess] = result.success ? 1.0 : 0.0;
  info[kInfoCollision] = result.collision ? 1.0 : 0.0;
  // The paper's episode ends only by its task (landing, the ground): no time limit.
  return {result.reward, result.done, false};
}

std::vector<std::string> UavTask::info_names() const { return {"x", "y", "z", "psi", "psi_dot", "success", "collision"}; }

void UavTask::observe(const double* state, const double* goal, float* observation) const {
  normalizer_.apply(make_observation(read_state(state), read_goal(goal)), observation);
}

void UavTask::current_state(double* state) const { write_state(environment_.state(), state); }

void UavTask::achieved_goal(double* goal) const {
  goal[0] = environment_.state().x;
  goal[1] = environment_.state().y;
}

void UavTask::desired_goal(double* goal) const {
  goal[0] = environment_.goal().x;
  goal[1] = environment_.goal().y;
}

void UavTask::set_desired_goal(const double* goal, float* observation) {
  environment_.reset_to(environment_.state(), read_goal(goal));
  normalizer_.apply(make_observation(environment_.state(), environment_.goal()), observation);
}

GoalEpisode UavTask::goal_episode(const EpisodeRecord& episode) const {
  const int T = episode.transitions();
  if (static_cast<int>(episode.states.size()) != T + 1) {
    throw std::logic_error("UavTask: an episode needs one more state than actions");
  }
  GoalEpisode out;
  out.state_size = state_size();
  out.goal_size = goal_size();
  out.action_size = action_size();
  out.info_size = static_cast<int>(UavState::kSize) + 2;
  out.desired_goal = {episode.goal.x, episode.goal.y};
  out.actions = episode.actions;
  out.states.resize(episode.states.size() * UavState::kSize);
  out.achieved_goals.reserve(episode.states.size() * Goal::kSize);
  out.infos.resize(static_cast<std::size_t>(T) * static_cast<std::size_t>(out.info_size));
  for (std::size_t i = 0; i < episode.states.size(); ++i) {
    const UavState& s = episode.states[i];
    write_state(s, out.states.data() + i * UavState::kSize);
    out.achieved_goals.push_back(s.x);
    out.achieved_goals.push_back(s.y);
    if (i == 0) continue;
    double* info = out.infos.data() + (i - 1) * static_cast<std::size_t>(out.info_size);
    write_state(s, info);
    info[kInfoSuccess] = environment_.success(s, episode.goal) ? 1.0 : 0.0;
    info[kInfoCollision] = environment_.collision_world().collides(s) ? 1.0 : 0.0;
  }
  return out;
}

EpisodeRecord UavTask::episode_record(const GoalEpisode& episode) {
  EpisodeRecord record;
  record.goal = read_goal(episode.desired_goal.data());
  for (std::size_t i = 0; i + UavState::kSize <= episode.states.size(); i += UavState::kSize) {
    record.states.push_back(read_state(episode.states.data() + i));
  }
  record.actions = episode.actions;
  return record;
}

// The reward depends on the whole state reached (altitude, obstacles), which
// the step's info carries; the achieved goal is its (x, y).
double UavTask::compute_reward(const double*, const double* desired, const double* info) const {
  return environment_.reward(read_state(info), read_goal(desired));
}

bool UavTask::compute_terminated(const double*, const double* desired, const double* info) const {
  return environment_.done(read_state(info), read_goal(desired));
}

}  // namespace uavbench::rl

// --- The UAV scenes' registry entry (environment_registry.hpp) -------------

namespace uavbench::rl {

std::unique_ptr<UavTask> make_uav_task(const Scene& scene, const TrainerConfig& config) {
  return std::make_unique<UavTask>(learner_scene(scene, config),
                                   ObservationNormalizer::for_scene(scene, config.goal_features),
                                   ActionScaling::for_scene(scene));
}

EnvironmentEntry uav_environment_entry() {
  EnvironmentEntry entry;
  entry.prefix = "";
  entry.kind = "uav";
  entry.summary = "the UAV scenes of the paper: a built-in name (uavbench scenes) or a YAML file";
  entry.make = [](const std::string& scene, const SettingList& settings) -> std::unique_ptr<Environment> {
    return make_uav_task(load_scene(scene), known_loop_settings<TrainerConfig>(settings));
  };
  entry.capabilities = {/*goal_conditioned=*/true, /*flyable_scene=*/true};
  entry.loop = {LoopDefaults::Unit::kEpisode, LoopDefaults::Unit::kEpisode};
  return entry;
}

}  // namespace uavbench::rl
