#pragma once

// The columns of a suite cell's CSV files, one struct of names each; the
// files and where they live are in cell_files.hpp, which includes this.

#include <string>

namespace uavbench {

// Readers find columns by name and ignore the ones they do not know, so a
// column is added without breaking a reader. header() is what the writer
// puts first, in the order of its rows' fields.

// train/curve.csv of a UAV run: one row per training episode, wall_s counted
// from the start of training; random_start only when the run explores
// (exploring_starts, demonstration states), 1 for an episode that did not
// start at the scene's start.
struct CurveColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kSteps = "steps";
  static constexpr const char* kReturn = "return";
  static constexpr const char* kSuccess = "success";  // landed
  static constexpr const char* kCollided = "collided";
  static constexpr const char* kRandomStart = "random_start";
  static constexpr const char* kWallS = "wall_s";
  static std::string header(bool explores);
};

// train/evals.csv of a UAV run: one row per deterministic evaluation;
// collided is blank in rows resumed from before it was recorded.
struct EvalsColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kReturn = "return";
  static constexpr const char* kSuccess = "success";  // landed
  static constexpr const char* kSteps = "steps";
  static constexpr const char* kCollided = "collided";
  static std::string header();
};

// train/losses.csv of a UAV run: one row per training episode, its losses
// averaged over the episode's gradient updates (blank where none measured).
struct LossesColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kUpdates = "updates";
  static constexpr const char* kCriticLoss = "critic_loss";
  static constexpr const char* kActorLoss = "actor_loss";
  static constexpr const char* kAlpha = "alpha";
  static constexpr const char* kQ = "q";
  static constexpr const char* kCloned = "cloned";
};

// train/curve.csv of a MuJoCo run (docs/mujoco.md); goal only on a
// velocity-goal task.
struct LocomotionCurveColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kSteps = "steps";
  static constexpr const char* kEnvSteps = "env_steps";
  static constexpr const char* kReturn = "return";
  static constexpr const char* kTerminated = "terminated";
  static constexpr const char* kGoal = "goal";
  static constexpr const char* kMeanVelocity = "mean_velocity";
  static constexpr const char* kWallS = "wall_s";
  static std::string header(bool goals);
};

// train/evals.csv of a MuJoCo run; velocity_error only on a velocity-goal task.
struct LocomotionEvalsColumns {
  static constexpr const char* kEnvSteps = "env_steps";
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kMeanReturn = "mean_return";
  static constexpr const char* kStdReturn = "std_return";
  static constexpr const char* kMinReturn = "min_return";
  static constexpr const char* kMaxReturn = "max_return";
  static constexpr const char* kMeanSteps = "mean_steps";
  static constexpr const char* kVelocityError = "velocity_error";
  static std::string header(bool goals);
};

// path.csv (train/, plan/; any path file, docs/cli.md): one row per state,
// the torque applied from it (0 in the last row). env/path.hpp reads and
// writes it.
struct PathColumns {
  static constexpr const char* kT = "t";
  static constexpr const char* kX = "x";
  static constexpr const char* kY = "y";
  static constexpr const char* kZ = "z";
  static constexpr const char* kPsi = "psi";
  static constexpr const char* kPsiDot = "psi_dot";
  static constexpr const char* kTau = "tau";
  static std::string header();
};

// eval/tracking.csv: what the report's figures read of it (the file has
// more columns: eval/tracking/tracking_csv.hpp writes them all).
struct TrackingColumns {
  static constexpr const char* kT = "t";
  static constexpr const char* kPosError = "pos_error";
  static constexpr const char* kYawError = "yaw_error";
};

}  // namespace uavbench
