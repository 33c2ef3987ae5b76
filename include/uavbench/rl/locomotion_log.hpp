#pragma once

// What a locomotion run (locomotion_trainer.hpp) has done so far, and the
// tables it writes (docs/mujoco.md, "Outputs of a MuJoCo run"):
//   curve.csv  one row per training episode
//   evals.csv  one row per evaluation (eval_episodes deterministic episodes)
// Saved with the training state, so that a resumed run writes the same tables.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace uavbench::rl {

struct LocomotionEpisodeRow {
  int episode = 0;               // 1-based
  int steps = 0;                 // control steps of the episode
  std::uint64_t env_steps = 0;   // of the run, at the episode's end
  double episode_return = 0.0;
  bool terminated = false;       // ended by the task (fallen), not by the time limit
  double goal = std::numeric_limits<double>::quiet_NaN();  // target velocity (velocity goals), NaN without
  double mean_velocity = 0.0;    // forward velocity averaged over the episode
  double wall_s = 0.0;
};

struct LocomotionEvalRow {
  std::uint64_t env_steps = 0;
  int episode = 0;  // training episodes finished before it
  double mean_return = 0.0;
  double std_return = 0.0;  // population standard deviation over the episodes
  double min_return = 0.0;
  double max_return = 0.0;
  double mean_steps = 0.0;
  // Velocity goals: |v - v*| averaged over every step of every episode; NaN without.
  double velocity_error = std::numeric_limits<double>::quiet_NaN();
};

struct LocomotionHistory {
  std::uint64_t env_steps = 0;
  int episode = 0;
  std::uint64_t updates = 0;
  double wall_before_s = 0.0;  // wall time of earlier sessions
  double update_s = 0.0;       // time in gradient steps, all sessions
  double env_s = 0.0;          // time in MuJoCo (training steps), all sessions
  double best_mean_return = -std::numeric_limits<double>::infinity();
  std::uint64_t best_env_steps = 0;  // 0: no evaluation yet
  std::vector<LocomotionEpisodeRow> curve;
  std::vector<LocomotionEvalRow> evals;
};

std::string locomotion_curve_csv(const std::vector<LocomotionEpisodeRow>& rows, bool goals);
std::string locomotion_evals_csv(const std::vector<LocomotionEvalRow>& rows, bool goals);

// One progress line on stderr.
struct LocomotionProgress {
  std::string agent;
  std::string scene;
  std::uint64_t seed = 0;
  std::uint64_t target_steps = 0;
  double wall_s = 0.0;
  double steps_per_s = 0.0;  // this session
  double alpha = 0.0;        // SAC's temperature, 0 for the others
};
void print_locomotion_progress(const LocomotionProgress& progress, const LocomotionHistory& history);

}  // namespace uavbench::rl
