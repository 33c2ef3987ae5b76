#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {

// What a suite knows about how long its cells take: a learning cell runs
// for tens of minutes and a planning cell for seconds, so "cells left times
// the mean cell" says little; the estimate keeps the kinds apart. A learner
// on a MuJoCo task is counted in environment steps (`steps` > 0), one on a
// UAV scene in episodes: their paces are kept apart too.

struct FinishedCellTime {
  bool learner = false;
  int episodes = 0;      // learners on UAV scenes: training episodes
  double train_s = 0.0;  // learners: training, across every session
  double rest_s = 0.0;   // the rest of the cell: planning, replay, tracking
  std::uint64_t steps = 0;  // learners on MuJoCo tasks: environment steps (episodes 0)
};

struct RunningCellProgress {
  std::string dir;        // cells/<method>/<scene>/seed-<k>
  bool learner = false;
  double elapsed_s = 0.0;  // since this suite run started the cell
  // Training only: episodes done of episodes, and its wall time so far
  // (across sessions); episodes_done < 0 while the run has not reported.
  int episodes_done = -1;
  int episodes = 0;
  double train_wall_s = 0.0;
  // MuJoCo tasks (steps > 0): environment steps done of steps, from run.json's
  // locomotion block; what they are timed and described by.
  std::uint64_t steps_done = 0;
  std::uint64_t steps = 0;
};

struct PendingCell {
  bool learner = false;
  int episodes = 0;  // learners on UAV scenes
  std::uint64_t steps = 0;  // learners on MuJoCo tasks
};

// A cell still to run, as the estimate counts it: a learner by its budget
// of its scene's kind (episodes, or a MuJoCo task's steps).
PendingCell pending_cell(const SuiteCell& cell);

struct SuiteWorkLeft {
  std::vector<PendingCell> pending;  // in the order the suite starts them
  std::vector<RunningCellProgress> running;
};

// Seconds until the last cell finishes with `jobs` cells at a time. Each
// cell is timed from the finished cells of its kind (a learner by seconds
// per training episode, since suites mix budgets), a running trainer by its
// own pace, and the pending cells are handed out in order to whichever
// worker frees up first: at the tail of a suite a long cell cannot be
// shared between workers. nullopt while a kind of cell still to run has no
// time to go by.
std::optional<double> estimate_remaining_s(const std::vector<FinishedCellTime>& finished, const SuiteWorkLeft& left,
                                           int jobs);

// A finished cell's time from its cell.json (and train/run.json, whose wall
// time covers every session of a resumed training); nullopt if unreadable,
// since an estimate does without it.
std::optional<FinishedCellTime> read_finished_cell_time(const std::filesystem::path& cell_dir);

// A running cell's training progress from train/run.json, which the trainer
// rewrites at every evaluation; the fields stay unset until it exists and
// has all three of them. A MuJoCo run also sets steps_done and steps.
void read_training_progress(const std::filesystem::path& cell_dir, RunningCellProgress& cell);

// "1h2m3s", "4m5s", "6s".
std::string format_duration(double seconds);

// Now, as "2026-12-16T20:45:58Z", for the records of a suite's sessions.
std::string utc_now();

// "sac/env1/seed-2 episode 1125/2000", "sac/mujoco-hopper/seed-1 step
// 12000/1000000" or "ompl-rrt/env2/seed-1".
std::string describe_running_cell(const RunningCellProgress& cell);

}  // namespace uavbench
