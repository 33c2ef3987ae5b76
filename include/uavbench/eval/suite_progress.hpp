#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace uavbench {

// What a suite knows about how long its cells take: a learning cell runs
// for tens of minutes and a planning cell for seconds, so "cells left times
// the mean cell" says little; the estimate keeps the two kinds apart.

struct FinishedCellTime {
  bool learner = false;
  double wall_s = 0.0;  // the whole cell: training across every session, then eval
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
};

struct SuiteWorkLeft {
  int pending_learners = 0;
  int pending_planners = 0;
  std::vector<RunningCellProgress> running;
};

// Seconds until the last cell finishes with `jobs` cells at a time, from
// the finished cells' times and the running trainers' rates; nullopt while
// a kind of cell still to run has no time to go by.
std::optional<double> estimate_remaining_s(const std::vector<FinishedCellTime>& finished, const SuiteWorkLeft& left,
                                           int jobs);

// A finished cell's time from its cell.json (and train/run.json, whose wall
// time covers every session of a resumed training); nullopt if unreadable.
std::optional<FinishedCellTime> read_finished_cell_time(const std::filesystem::path& cell_dir);

// A running cell's training progress from train/run.json, which the trainer
// rewrites at every evaluation; the fields stay unset until it exists.
void read_training_progress(const std::filesystem::path& cell_dir, RunningCellProgress& cell);

// "sac/env1/seed-2 episode 1125/2000" or "ompl-rrt/env2/seed-1".
std::string describe_running_cell(const RunningCellProgress& cell);

}  // namespace uavbench
