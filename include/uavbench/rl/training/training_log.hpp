#pragma once

// What a training run has done so far and the files and lines that tell it:
// curve.csv, evals.csv, losses.csv (docs/cli.md, "What each command writes";
// a run counted in steps', docs/mujoco.md, "Outputs of a MuJoCo run") and the
// progress line on stderr, for every environment: one history, one row of
// each table, written by one writer (csv_table.hpp) with the columns that
// TableColumns chooses, named in core/cell_columns.hpp (the cell contract).
// The history is saved with the training state (training_state.hpp), so
// that a resumed run writes the same tables.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "uavbench/rl/agents/agent.hpp"

namespace uavbench::rl {

// One training episode: a row of curve.csv. The first fields every run
// fills; a run counted in environment steps fills the last four too.
struct CurveRow {
  int episode = 0;  // 1-based
  int steps = 0;    // environment steps of the episode
  double episode_return = 0.0;
  bool success = false;
  bool collided = false;
  bool random_start = false;  // exploring starts: not from the scene's start
  double wall_s = 0.0;
  std::uint64_t env_steps = 0;  // of the run, at the episode's end
  bool terminated = false;      // ended by the task, not by the time limit
  double goal = std::numeric_limits<double>::quiet_NaN();  // the drawn target (velocity goals), NaN without
  double mean_velocity = 0.0;   // the task's forward velocity averaged over the episode
};

// One deterministic evaluation: a row of evals.csv. Counted in episodes it
// is one flight from the scene's start; counted in steps, several episodes
// (policy_evaluation.hpp), their return averaged.
struct EvalRow {
  int episode = 0;  // training episodes finished before it
  double episode_return = 0.0;
  bool success = false;
  int steps = 0;
  // Whether the path hit an obstacle; unknown for rows resumed from a
  // training state saved before evaluations recorded it.
  std::optional<bool> collided;
  std::uint64_t env_steps = 0;
  double std_return = 0.0;  // population standard deviation over the episodes
  double min_return = 0.0;
  double max_return = 0.0;
  double mean_steps = 0.0;
  // Planned goals: the goal error averaged over every step of every episode; NaN without.
  double velocity_error = std::numeric_limits<double>::quiet_NaN();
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
  std::uint64_t env_steps = 0;
  std::uint64_t updates = 0;
  double wall_before_s = 0.0;  // wall time of earlier sessions of a resumed run
  double update_s = 0.0;
  double env_s = 0.0;          // time in the environment's training steps, all sessions
  double best_return = -std::numeric_limits<double>::infinity();  // of the best evaluation (best.bin)
  int best_episode = -1;               // -1: no evaluation yet
  std::uint64_t best_env_steps = 0;    // counted in steps: where it was
  std::vector<CurveRow> curve;
  std::vector<EvalRow> evals;
  // From the first episode, or from the episode a run resumed from a
  // training state older than checkpoint format 4 (which kept none).
  // Counted in episodes only.
  std::vector<LossRow> losses;

  int training_successes() const;
  // Of the last `count` evaluations, those that landed.
  int evaluations_landed(std::size_t count) const;
};

// Which columns a run's tables have, from its budget and its environment.
// Counted in episodes: the paper's (core/cell_columns.hpp, CurveColumns,
// EvalsColumns), random_start only when the run starts episodes elsewhere
// than the scene's start. Counted in steps: SB3's (LocomotionCurveColumns,
// LocomotionEvalsColumns), the goal and its error only where the loop draws
// the goals, the mean velocity only where the task reports one.
struct TableColumns {
  bool counted_in_steps = false;
  bool random_start = false;
  bool goal = false;
  bool mean_velocity = false;
};

std::string curve_csv(const std::vector<CurveRow>& rows, const TableColumns& columns);
// `collided` is blank for rows that do not know it.
std::string evals_csv(const std::vector<EvalRow>& rows, const TableColumns& columns);
// losses.csv; NaN is blank.
std::string losses_csv(const std::vector<LossRow>& rows);

// One progress line on stderr.
struct ProgressLine {
  std::string agent, scene;
  std::uint64_t seed = 0;
  std::uint64_t target = 0;      // episodes, or environment steps when counted in steps
  double wall_s = 0.0;           // of the whole run
  double per_s = 0.0;            // episodes (or steps) per second of this session, for the ETA
  double alpha = 0.0;            // the agent's last temperature
  // With a reverse curriculum: its start's index in a demonstration of
  // `curriculum_states` states (0 once it is over); none: curriculum_states 0.
  int curriculum_start = 0, curriculum_states = 0;
};
void print_progress(const ProgressLine& line, const TrainingHistory& history, bool counted_in_steps);

// H:MM:SS, for progress lines.
std::string format_duration(double seconds);

}  // namespace uavbench::rl
