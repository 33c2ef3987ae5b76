#pragma once

// What a training run has done so far and the files and lines that tell it:
// curve.csv, evals.csv, losses.csv (docs/cli.md, "What each command writes";
// a MuJoCo run's, docs/mujoco.md, "Outputs of a MuJoCo run") and the progress
// line on stderr, for every environment kind: the tables are written by one
// writer (csv_table.hpp) from the columns each kind declares here, named in
// core/cell_columns.hpp (the cell contract). The history is saved with the training state
// (training_state.hpp, either kind), so that a resumed run writes
// the same tables.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "uavbench/rl/agents/agent.hpp"

namespace uavbench::rl {

// One training episode: a row of curve.csv.
struct CurveRow {
  int episode = 0;
  int steps = 0;
  double episode_return = 0.0;
  bool success = false;
  bool collided = false;
  bool random_start = false;  // exploring starts: not from the scene's start
  double wall_s = 0.0;
};

// One deterministic evaluation: a row of evals.csv.
struct EvalRow {
  int episode = 0;
  double episode_return = 0.0;
  bool success = false;
  int steps = 0;
  // Whether the path hit an obstacle; unknown for rows resumed from a
  // training state saved before evaluations recorded it.
  std::optional<bool> collided;
};

// The updates after one training episode, averaged: a row of losses.csv.
// Unmeasured numbers are NaN (blank in the file): all of them before the
// first update, the actor's where no update took an actor step.
struct LossRow {
  int episode = 0;
  int updates = 0;
  double critic = 0.0;
  double actor = 0.0;
  double alpha = 0.0;   // after the episode's last update
  double q = 0.0;       // UpdateLosses::q
  double cloned = 0.0;  // UpdateLosses::cloned
};

// Averages the updates after one episode into its LossRow.
class LossAverager {
 public:
  void add(const UpdateLosses& losses);
  LossRow row(int episode) const;

 private:
  int updates_ = 0, actor_steps_ = 0;
  double critic_ = 0.0, actor_ = 0.0, q_ = 0.0, cloned_ = 0.0, alpha_ = 0.0;
};

// Progress of a run across its sessions (what --resume continues from).
struct TrainingHistory {
  int episode = 0;  // episodes done
  std::uint64_t total_steps = 0;
  std::uint64_t updates = 0;
  double wall_before_s = 0.0;  // wall time of earlier sessions of a resumed run
  double update_s = 0.0;
  double best_return = -std::numeric_limits<double>::infinity();  // of the best evaluation (best.bin)
  int best_episode = -1;            // -1: no evaluation yet
  std::vector<CurveRow> curve;
  std::vector<EvalRow> evals;
  // From the first episode, or from the episode a run resumed from a
  // training state older than checkpoint format 4 (which kept none).
  std::vector<LossRow> losses;

  int training_successes() const;
  // Of the last `count` evaluations, those that landed.
  int evaluations_landed(std::size_t count) const;
};

// curve.csv; the random_start column only when the run explores
// (`explores`), so that runs without exploring starts keep the contract's
// columns.
std::string curve_csv(const std::vector<CurveRow>& rows, bool explores);
// evals.csv; `collided` is blank for rows that do not know it.
std::string evals_csv(const std::vector<EvalRow>& rows);
// losses.csv; NaN is blank.
std::string losses_csv(const std::vector<LossRow>& rows);

// One progress line on stderr.
struct ProgressLine {
  std::string agent, scene;
  std::uint64_t seed = 0;
  int target_episodes = 0;
  double wall_s = 0.0;           // of the whole run
  double episodes_per_s = 0.0;   // of this session, for the ETA
  double alpha = 0.0;            // the agent's last temperature
  // With a reverse curriculum: its start's index in a demonstration of
  // `curriculum_states` states (0 once it is over); none: curriculum_states 0.
  int curriculum_start = 0, curriculum_states = 0;
};
void print_progress(const ProgressLine& line, const TrainingHistory& history);

// A MuJoCo run (locomotion_trainer.hpp): its rows and history.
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

// A MuJoCo run's curve.csv and evals.csv; goal and velocity_error only on a
// velocity-goal task (`goals`).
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


// H:MM:SS, for progress lines.
std::string format_duration(double seconds);

}  // namespace uavbench::rl
