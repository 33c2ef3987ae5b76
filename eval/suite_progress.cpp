#include "uavbench/eval/suite_progress.hpp"

#include <algorithm>
#include <exception>

#include <nlohmann/json.hpp>

#include "uavbench/env/io.hpp"

namespace uavbench {

namespace fs = std::filesystem;

namespace {

std::optional<double> mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

}  // namespace

std::optional<double> estimate_remaining_s(const std::vector<FinishedCellTime>& finished, const SuiteWorkLeft& left,
                                           int jobs) {
  std::vector<double> learner_times, planner_times;
  for (const FinishedCellTime& cell : finished) (cell.learner ? learner_times : planner_times).push_back(cell.wall_s);
  // Before any learning cell has finished, a running trainer's pace so far
  // projects the length of a whole one.
  if (learner_times.empty()) {
    for (const RunningCellProgress& cell : left.running) {
      if (cell.learner && cell.episodes_done > 0) {
        learner_times.push_back(cell.train_wall_s * cell.episodes / cell.episodes_done);
      }
    }
  }
  const std::optional<double> learner_cell = mean_of(learner_times);
  const std::optional<double> planner_cell = mean_of(planner_times);

  double work = 0.0;     // cell-seconds still to run
  double longest = 0.0;  // no schedule ends before its longest running cell
  for (const RunningCellProgress& cell : left.running) {
    double rest = 0.0;
    if (cell.learner && cell.episodes_done > 0) {
      rest = cell.train_wall_s * (cell.episodes - cell.episodes_done) / cell.episodes_done;
    } else {
      const std::optional<double>& typical = cell.learner ? learner_cell : planner_cell;
      if (!typical) return std::nullopt;
      rest = std::max(0.0, *typical - cell.elapsed_s);
    }
    work += rest;
    longest = std::max(longest, rest);
  }
  if (left.pending_learners > 0) {
    if (!learner_cell) return std::nullopt;
    work += left.pending_learners * *learner_cell;
  }
  if (left.pending_planners > 0) {
    if (!planner_cell) return std::nullopt;
    work += left.pending_planners * *planner_cell;
  }
  return std::max(longest, work / std::max(1, jobs));
}

std::optional<FinishedCellTime> read_finished_cell_time(const fs::path& cell_dir) {
  try {
    const auto cell = nlohmann::json::parse(read_file((cell_dir / "cell.json").string()));
    FinishedCellTime time;
    time.learner = cell.at("kind") == "learner";
    for (const auto& step : cell.at("steps")) {
      double wall = step.at("wall_s").get<double>();
      if (step.at("step") == "train") {
        // A resumed run's own step saw only its last session.
        const auto run = nlohmann::json::parse(read_file((cell_dir / "train" / "run.json").string()));
        wall = run.at("timings").at("wall_s").get<double>();
      }
      time.wall_s += wall;
    }
    return time;
  } catch (const std::exception&) {
    return std::nullopt;  // an estimate does without it
  }
}

void read_training_progress(const fs::path& cell_dir, RunningCellProgress& cell) {
  const fs::path run_file = cell_dir / "train" / "run.json";
  if (!fs::exists(run_file)) return;
  try {
    const auto run = nlohmann::json::parse(read_file(run_file.string()));
    cell.episodes = run.at("episodes").get<int>();
    cell.episodes_done = run.at("episodes_done").get<int>();
    cell.train_wall_s = run.at("timings").at("wall_s").get<double>();
  } catch (const std::exception&) {
    // Read while being replaced, or not yet complete: the next look will do.
  }
}

std::string describe_running_cell(const RunningCellProgress& cell) {
  const std::string name = cell.dir.rfind("cells/", 0) == 0 ? cell.dir.substr(6) : cell.dir;
  if (!cell.learner || cell.episodes_done < 0) return name;
  return name + " episode " + std::to_string(cell.episodes_done) + "/" + std::to_string(cell.episodes);
}

}  // namespace uavbench
