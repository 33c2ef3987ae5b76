#pragma once

// The UAV scene of the paper behind the training loop's environment
// interface (rl/training/environment.hpp): the goal-conditioned UavEnvironment seen
// through the observation normalisation and action scaling a run trains
// with. The goal is the landing square's centre (x, y); a state achieves
// its own (x, y); reward and termination are the scene's r(s_{t+1}, g) and
// done(s_{t+1}, g), so a relabelled transition is scored exactly as the
// environment would have scored it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/training/environment.hpp"
#include "uavbench/rl/training/hindsight_relabeller.hpp"
#include "uavbench/rl/training/observation_normalizer.hpp"

namespace uavbench::rl {

// One finished UAV episode as the environment flew it: T + 1 states, T
// actions (normalised to [-1, 1]), and the goal it was flown towards.
struct EpisodeRecord {
  Goal goal;
  std::vector<UavState> states;
  std::vector<float> actions;
  int transitions() const { return static_cast<int>(actions.size()); }
};

class UavTask final : public Environment, public GoalEnvironment {
 public:
  // Info of a step: the state it reached, whether that is in the landing
  // square and whether it collides (what curve.csv counts).
  static constexpr int kInfoSuccess = static_cast<int>(UavState::kSize);
  static constexpr int kInfoCollision = kInfoSuccess + 1;

  UavTask(Scene scene, const ObservationNormalizer& normalizer, const ActionScaling& scaling);

  UavEnvironment& uav() { return environment_; }
  const UavEnvironment& uav() const { return environment_; }
  const ObservationNormalizer& normalizer() const { return normalizer_; }
  const ActionScaling& scaling() const { return scaling_; }

  // Environment
  int observation_size() const override { return normalizer_.size(); }
  int action_size() const override { return static_cast<int>(kActionSize); }
  void reset(std::uint64_t seed, float* observation) override;
  EnvironmentStep step(const float* action, float* observation, double* info) override;
  std::vector<std::string> info_names() const override;
  double start_reward() const override { return environment_.start_reward(); }
  GoalEnvironment* goals() override { return this; }
  const GoalEnvironment* goals() const override { return this; }

  // GoalEnvironment
  int goal_size() const override { return static_cast<int>(Goal::kSize); }
  int state_size() const override { return static_cast<int>(UavState::kSize); }
  void observe(const double* state, const double* goal, float* observation) const override;
  void current_state(double* state) const override;
  void achieved_goal(double* goal) const override;
  void desired_goal(double* goal) const override;
  void set_desired_goal(const double* goal, float* observation) override;
  bool start_achieves_goal() const override { return true; }
  double compute_reward(const double* achieved, const double* desired, const double* info) const override;
  bool compute_terminated(const double* achieved, const double* desired, const double* info) const override;

  // `episode` as relabelling reads it (hindsight_relabeller.hpp), and back.
  GoalEpisode goal_episode(const EpisodeRecord& episode) const;
  static EpisodeRecord episode_record(const GoalEpisode& episode);

  // The flat forms of a state and a goal, and back.
  static void write_state(const UavState& state, double* out);
  static UavState read_state(const double* values);
  static Goal read_goal(const double* values) { return {values[0], values[1]}; }

 private:
  UavEnvironment environment_;
  ObservationNormalizer normalizer_;
  ActionScaling scaling_;
};

struct TrainerConfig;
// The task a run with these loop settings trains on in `scene`: its
// learner_scene() (margins, landing bonus; trainer.hpp) seen through the
// scene's own normalisation (with the run's goal features) and scaling.
std::unique_ptr<UavTask> make_uav_task(const Scene& scene, const TrainerConfig& config);

}  // namespace uavbench::rl
