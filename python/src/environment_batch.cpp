#include "environment_batch.hpp"

#include <string>

#include "uavbench/core/error.hpp"

namespace uavbench::python {

void write_observation(const UavState& state, const Goal& goal, double* out) {
  const Observation observation = make_observation(state, goal);
  for (std::size_t i = 0; i < observation.size(); ++i) out[i] = observation[i];
}

UavState state_from(const double* values) { return {values[0], values[1], values[2], values[3], values[4]}; }

EnvironmentBatch::EnvironmentBatch(const Scene& scene, int count, int max_episode_steps, bool auto_reset)
    : max_episode_steps_(max_episode_steps), auto_reset_(auto_reset) {
  if (count < 1) throw InputError("num_envs=" + std::to_string(count) + ": must be >= 1");
  if (max_episode_steps < 0) {
    throw InputError("max_episode_steps=" + std::to_string(max_episode_steps) + ": must be >= 1 (or None: no limit)");
  }
  environments_.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) environments_.emplace_back(scene);
  phases_.assign(static_cast<std::size_t>(count), Phase::kNotReset);
  seeds_.assign(static_cast<std::size_t>(count), 0);
}

void EnvironmentBatch::start(int index, double* observation, double* start_reward) {
  const UavEnvironment& environment = environments_[static_cast<std::size_t>(index)];
  write_observation(environment.state(), environment.goal(), observation);
  *start_reward = environment.start_reward();
  // A start that is already terminal is an episode of one state (replay.hpp).
  const bool ended = environment.done(environment.state(), environment.goal());
  phases_[static_cast<std::size_t>(index)] = ended ? Phase::kEnded : Phase::kRunning;
}

void EnvironmentBatch::reset_all(std::uint64_t seed, double* observations, double* start_rewards) {
  for (int i = 0; i < size(); ++i) {
    reset_one(i, seed + static_cast<std::uint64_t>(i), observations + i * kObservationValues, start_rewards + i);
  }
}

void EnvironmentBatch::reset_one(int index, std::uint64_t seed, double* observation, double* start_reward) {
  environments_.at(static_cast<std::size_t>(index)).reset(seed);
  seeds_[static_cast<std::size_t>(index)] = seed;
  start(index, observation, start_reward);
}

void EnvironmentBatch::reset_one_to(int index, const UavState& start_state, const Goal& goal, double* observation,
                                    double* start_reward) {
  environments_.at(static_cast<std::size_t>(index)).reset_to(start_state, goal);
  start(index, observation, start_reward);
}

void EnvironmentBatch::step(const double* torques, const BatchStepOutput& out) {
  const auto count = static_cast<std::uint64_t>(size());
  for (int i = 0; i < size(); ++i) {
    const auto at = static_cast<std::size_t>(i);
    if (phases_[at] == Phase::kNotReset) throw InputError("step() before reset(): call reset() first");
    if (phases_[at] == Phase::kEnded) {
      throw InputError("step() after the episode ended (terminated or truncated): call reset() first");
    }
    UavEnvironment& environment = environments_[at];
    const StepResult result = environment.step(torques[i]);
    const bool truncated = !result.done && max_episode_steps_ > 0 && environment.steps_taken() >= max_episode_steps_;
    double* observation = out.observations + i * kObservationValues;
    write_observation(result.state, environment.goal(), observation);
    write_observation(result.state, environment.goal(), out.final_observations + i * kObservationValues);
    out.rewards[i] = result.reward;
    out.terminated[i] = result.done;
    out.truncated[i] = truncated;
    out.success[i] = result.success;
    out.collision[i] = result.collision;
    out.start_rewards[i] = 0.0;
    if (result.done || truncated) {
      phases_[at] = Phase::kEnded;
      if (auto_reset_) reset_one(i, seeds_[at] + count, observation, out.start_rewards + i);
    }
    out.seeds[i] = seeds_[at];
  }
}

void EnvironmentBatch::compute_rewards(int count, const double* desired_goals, const double* states, double* rewards) const {
  const UavEnvironment& environment = environments_.front();
  for (int i = 0; i < count; ++i) {
    const Goal goal{desired_goals[i * kGoalSize], desired_goals[i * kGoalSize + 1]};
    rewards[i] = environment.reward(state_from(states + i * kStateSize), goal);
  }
}

void EnvironmentBatch::compute_terminated(int count, const double* desired_goals, const double* states, bool* terminated) const {
  const UavEnvironment& environment = environments_.front();
  for (int i = 0; i < count; ++i) {
    const Goal goal{desired_goals[i * kGoalSize], desired_goals[i * kGoalSize + 1]};
    terminated[i] = environment.done(state_from(states + i * kStateSize), goal);
  }
}

}  // namespace uavbench::python
