#include "uavbench/eval/suite/suite_progress.hpp"

#include <algorithm>
#include <ctime>
#include <exception>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/method_environment.hpp"

namespace uavbench {

namespace fs = std::filesystem;

namespace {

std::optional<double> mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// What one cell of each kind takes, from the cells that finished.
struct CellTimes {
  std::optional<double> seconds_per_episode;  // learners' training on UAV scenes
  double learner_rest_s = 0.0;                // learners' replay and tracking after it
  std::optional<double> seconds_per_step;     // learners' training on MuJoCo tasks (nothing after it)
  std::optional<double> planner_s;            // a whole planning cell
};

CellTimes cell_times(const std::vector<FinishedCellTime>& finished, const std::vector<RunningCellProgress>& running) {
  std::vector<double> paces, step_paces, learner_rests, planners;
  for (const FinishedCellTime& cell : finished) {
    if (!cell.learner) {
      planners.push_back(cell.train_s + cell.rest_s);
    } else if (cell.steps > 0) {
      step_paces.push_back(cell.train_s / static_cast<double>(cell.steps));
    } else if (cell.episodes > 0) {
      paces.push_back(cell.train_s / cell.episodes);
      learner_rests.push_back(cell.rest_s);
    }
  }
  // Before any learning cell of a kind has finished, the running trainers' pace.
  if (step_paces.empty()) {
    for (const RunningCellProgress& cell : running) {
      if (cell.learner && cell.steps > 0 && cell.steps_done > 0) {
        step_paces.push_back(cell.train_wall_s / static_cast<double>(cell.steps_done));
      }
    }
  }
  if (paces.empty()) {
    for (const RunningCellProgress& cell : running) {
      if (cell.learner && cell.steps == 0 && cell.episodes_done > 0) paces.push_back(cell.train_wall_s / cell.episodes_done);
    }
  }
  CellTimes times;
  times.seconds_per_episode = mean_of(paces);
  times.seconds_per_step = mean_of(step_paces);
  times.learner_rest_s = mean_of(learner_rests).value_or(0.0);
  times.planner_s = mean_of(planners);
  return times;
}

}  // namespace

std::optional<double> estimate_remaining_s(const std::vector<FinishedCellTime>& finished, const SuiteWorkLeft& left,
                                           int jobs) {
  const CellTimes times = cell_times(finished, left.running);
  auto whole_cell_s = [&](bool learner, int episodes, std::uint64_t steps) -> std::optional<double> {
    if (!learner) return times.planner_s;
    if (steps > 0) {
      if (!times.seconds_per_step) return std::nullopt;
      return *times.seconds_per_step * static_cast<double>(steps);
    }
    if (!times.seconds_per_episode) return std::nullopt;
    return *times.seconds_per_episode * episodes + times.learner_rest_s;
  };

  // When each worker frees up: first the running cells' rests.
  std::vector<double> free_at(static_cast<std::size_t>(std::max<int>(1, jobs)), 0.0);
  if (left.running.size() > free_at.size()) free_at.resize(left.running.size(), 0.0);
  for (std::size_t i = 0; i < left.running.size(); ++i) {
    const RunningCellProgress& cell = left.running[i];
    if (cell.learner && cell.steps > 0 && cell.steps_done > 0) {
      const double own_pace = cell.train_wall_s / static_cast<double>(cell.steps_done);
      free_at[i] = own_pace * static_cast<double>(cell.steps - std::min(cell.steps, cell.steps_done));
    } else if (cell.learner && cell.steps == 0 && cell.episodes_done > 0) {
      const double own_pace = cell.train_wall_s / cell.episodes_done;
      free_at[i] = own_pace * std::max(0, cell.episodes - cell.episodes_done) + times.learner_rest_s;
    } else {
      const std::optional<double> whole = whole_cell_s(cell.learner, cell.episodes, cell.steps);
      if (!whole) return std::nullopt;
      free_at[i] = std::max(0.0, *whole - cell.elapsed_s);
    }
  }
  // Then the pending cells, in order, each to the first worker free.
  for (const PendingCell& cell : left.pending) {
    const std::optional<double> whole = whole_cell_s(cell.learner, cell.episodes, cell.steps);
    if (!whole) return std::nullopt;
    *std::min_element(free_at.begin(), free_at.end()) += *whole;
  }
  return *std::max_element(free_at.begin(), free_at.end());
}

PendingCell pending_cell(const SuiteCell& cell) {
  PendingCell pending;
  pending.learner = cell.method->kind == SuiteMethod::Kind::kLearner;
  const LearnerBudget budget = learner_budget(*cell.method, cell.scene);
  pending.episodes = budget.episodes;
  pending.steps = budget.steps;
  return pending;
}

std::optional<FinishedCellTime> read_finished_cell_time(const fs::path& cell_dir) {
  try {
    const auto cell = read_cell_record<CellRecord>(kCellRecordFile.in_cell(cell_dir));
    FinishedCellTime time;
    time.learner = cell.kind == "learner";
    for (const CellStepRecord& step : cell.steps) {
      if (step.step == kTrainStep) {
        // Not the step's own wall time: a resumed run's step saw only its last session.
        const auto run = read_cell_record<TrainRunRecord>(kTrainRunFile.in_cell(cell_dir));
        time.train_s = run.timings.wall_s;
        if (run.locomotion) {
          time.steps = run.locomotion->steps_done;  // its episodes are whatever the task made them
        } else {
          time.episodes = run.episodes_done;
        }
      } else {
        time.rest_s += step.wall_s;
      }
    }
    return time;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void read_training_progress(const fs::path& cell_dir, RunningCellProgress& cell) {
  const fs::path run_file = kTrainRunFile.in_cell(cell_dir);
  if (!fs::exists(run_file)) return;
  try {
    const auto run = read_cell_record<TrainRunRecord>(run_file);
    cell.episodes = run.episodes;
    cell.episodes_done = run.episodes_done;
    cell.train_wall_s = run.timings.wall_s;
    if (run.locomotion) {
      cell.steps = run.locomotion->target_steps;
      cell.steps_done = run.locomotion->steps_done;
    }
  } catch (const std::exception&) {
    // A run.json of another format: the estimate does without it. (The
    // trainer replaces the file atomically, so it is never half-written.)
  }
}

std::string describe_running_cell(const RunningCellProgress& cell) {
  const std::string name = cell_name(cell.dir);
  if (!cell.learner || cell.episodes_done < 0) return name;
  if (cell.steps > 0) return name + " step " + std::to_string(cell.steps_done) + "/" + std::to_string(cell.steps);
  return name + " episode " + std::to_string(cell.episodes_done) + "/" + std::to_string(cell.episodes);
}

std::string format_duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  std::ostringstream out;
  if (s >= 3600) out << s / 3600 << "h";
  if (s >= 60) out << (s % 3600) / 60 << "m";
  out << s % 60 << "s";
  return out.str();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

}  // namespace uavbench
