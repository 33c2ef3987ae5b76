#pragma once

// The column names of the training log's CSV files (curve.csv, evals.csv,
// losses.csv), for every environment kind, in one place: training_log.cpp
// writes them, and the same names are the cell contract's (core's
// cell_columns.hpp declares them for the readers), so that these structs
// can become aliases of those.

namespace uavbench::rl {

// curve.csv of a UAV run; random_start only when the run explores.
struct CurveColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kSteps = "steps";
  static constexpr const char* kReturn = "return";
  static constexpr const char* kSuccess = "success";
  static constexpr const char* kCollided = "collided";
  static constexpr const char* kRandomStart = "random_start";
  static constexpr const char* kWallS = "wall_s";
};

// evals.csv of a UAV run.
struct EvalsColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kReturn = "return";
  static constexpr const char* kSuccess = "success";
  static constexpr const char* kSteps = "steps";
  static constexpr const char* kCollided = "collided";
};

// losses.csv (UAV runs).
struct LossesColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kUpdates = "updates";
  static constexpr const char* kCriticLoss = "critic_loss";
  static constexpr const char* kActorLoss = "actor_loss";
  static constexpr const char* kAlpha = "alpha";
  static constexpr const char* kQ = "q";
  static constexpr const char* kCloned = "cloned";
};

// curve.csv of a MuJoCo run; goal only on a velocity-goal task.
struct LocomotionCurveColumns {
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kSteps = "steps";
  static constexpr const char* kEnvSteps = "env_steps";
  static constexpr const char* kReturn = "return";
  static constexpr const char* kTerminated = "terminated";
  static constexpr const char* kGoal = "goal";
  static constexpr const char* kMeanVelocity = "mean_velocity";
  static constexpr const char* kWallS = "wall_s";
};

// evals.csv of a MuJoCo run; velocity_error only on a velocity-goal task.
struct LocomotionEvalsColumns {
  static constexpr const char* kEnvSteps = "env_steps";
  static constexpr const char* kEpisode = "episode";
  static constexpr const char* kMeanReturn = "mean_return";
  static constexpr const char* kStdReturn = "std_return";
  static constexpr const char* kMinReturn = "min_return";
  static constexpr const char* kMaxReturn = "max_return";
  static constexpr const char* kMeanSteps = "mean_steps";
  static constexpr const char* kVelocityError = "velocity_error";
};

}  // namespace uavbench::rl
