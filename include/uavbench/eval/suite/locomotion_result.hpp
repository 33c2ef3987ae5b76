#pragma once

// What the report needs of one finished MuJoCo cell (docs/mujoco.md, "In
// suites and reports"): such a cell only trains, so everything comes from
// train/run.json (its `locomotion` block and timings) and train/evals.csv.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace uavbench {

struct LocomotionCellResult {
  static constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

  // One periodic evaluation (a row of evals.csv).
  struct Evaluation {
    std::uint64_t env_steps = 0;
    double mean_return = kMissing;
    double mean_steps = kMissing;      // mean episode length: below the time limit, some episodes fell
    double velocity_error = kMissing;  // velocity goals only
  };

  std::string task;            // "hopper", "walker2d", "halfcheetah", "ant"
  bool velocity_goal = false;  // the -velocity variant
  std::string status;          // run.json's: complete, interrupted, diverged; "" without run.json
  std::uint64_t target_steps = 0;
  std::uint64_t steps_done = 0;  // environment steps run
  int episodes = 0;              // training episodes they made
  int eval_episodes = 0;         // deterministic episodes per evaluation
  // The last periodic evaluation (the run's result) and the best one.
  double final_return = kMissing;  // mean over its episodes
  double final_return_std = kMissing;
  double best_return = kMissing;
  std::uint64_t best_steps = 0;
  double final_velocity_error = kMissing;  // mean |v - v*| [m/s], velocity goals only
  // Time, every session of a resumed run together.
  double wall_s = kMissing;    // training wall time
  double env_s = kMissing;     // of it, in MuJoCo's steps
  double update_s = kMissing;  // of it, in gradient steps
  std::uint64_t updates = 0;
  double update_ms = kMissing;  // mean per gradient step
  std::vector<Evaluation> evaluations;  // in order of env_steps

  // A training episode of a velocity goal (a row of curve.csv): its target
  // and the forward velocity it reached, averaged over its steps.
  struct GoalEpisode {
    std::uint64_t env_steps = 0;  // at its end
    double goal = kMissing;       // v* [m/s]
    double mean_velocity = kMissing;
    bool terminated = false;  // the task ended it (a fall), before the time limit
  };
  std::vector<GoalEpisode> goal_episodes;  // velocity goals only, in order

  // The final evaluation's mean episode length; missing without evaluations.
  double final_mean_steps() const { return evaluations.empty() ? kMissing : evaluations.back().mean_steps; }
};

// Reads the MuJoCo cell whose training ran in `train` on `scene`
// (mujoco:TASK[-velocity]); what the directory lacks stays missing.
// InputError naming the file when one is not what the trainer writes.
LocomotionCellResult read_locomotion_result(const std::filesystem::path& train, const std::string& scene);

}  // namespace uavbench
