#include "uavbench/eval/suite/cell_bookkeeping.hpp"

#include <iostream>
#include <utility>

#include "uavbench/eval/suite/cell_runner.hpp"
#include "uavbench/eval/suite/method_environment.hpp"
#include "uavbench/eval/suite/suite_runner.hpp"

namespace uavbench {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

CellBookkeeping::CellBookkeeping(const SuiteSpec& spec, const SuiteRunOptions& options, const std::filesystem::path& out,
                                 std::vector<const SuiteCell*> cells, std::vector<FinishedCellTime> finished_times,
                                 SuiteRunSummary& summary)
    : spec_(spec), options_(options), out_(out), cells_(std::move(cells)), state_(cells_.size(), State::kPending),
      started_at_(cells_.size()), finished_times_(std::move(finished_times)), summary_(summary),
      cells_at_once_(options.jobs) {}

void CellBookkeeping::started(std::size_t cell, bool resumed) {
  state_[cell] = State::kStarted;
  started_at_[cell] = Clock::now();
  progress((resumed ? "resumed " : "started ") + cells_[cell]->dir);
}

void CellBookkeeping::mark_ended(std::size_t cell) {
  if (state_[cell] != State::kEnded) ++ended_;
  state_[cell] = State::kEnded;
}

void CellBookkeeping::finished(std::size_t cell) {
  mark_ended(cell);
  ++summary_.finished;
  if (auto time = read_finished_cell_time(out_ / cells_[cell]->dir)) finished_times_.push_back(*time);
  progress("finished " + cells_[cell]->dir);
}

void CellBookkeeping::failed(std::size_t cell, const std::string& reason) {
  mark_ended(cell);
  ++summary_.failed;
  summary_.failed_cells.push_back(cells_[cell]->dir + ": " + reason);
  progress("FAILED " + cells_[cell]->dir + ": " + reason);
}

void CellBookkeeping::interrupted(std::size_t cell) {
  mark_ended(cell);
  summary_.interrupted = true;
  progress("interrupted " + cells_[cell]->dir);
}

void CellBookkeeping::set_where(std::string where, int cells_at_once) {
  where_ = std::move(where);
  cells_at_once_ = cells_at_once;
}

double CellBookkeeping::seconds_since_last_line() const { return seconds_since(last_line_at_); }

SuiteWorkLeft CellBookkeeping::work_left() const {
  SuiteWorkLeft left;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const SuiteCell& cell = *cells_[i];
    if (state_[i] == State::kPending) left.pending.push_back(pending_cell(cell));
    if (state_[i] != State::kStarted) continue;
    RunningCellProgress running;
    running.dir = cell.dir;
    running.learner = is_learner(cell);
    const LearnerBudget budget = learner_budget(*cell.method, cell.scene);
    running.episodes = budget.episodes;
    running.steps = budget.steps;
    running.elapsed_s = seconds_since(started_at_[i]);
    if (running.learner) read_training_progress(out_ / cell.dir, running);
    left.running.push_back(running);
  }
  return left;
}

// Its callers skip it when quiet, before reading the trainers' files.
void CellBookkeeping::progress_with(const std::string& event, const SuiteWorkLeft& left) {
  const int done = summary_.finished + summary_.failed;
  std::cerr << "suite " << spec_.name << ": " << summary_.skipped + done << "/" << summary_.cells << " cells";
  if (summary_.failed) std::cerr << " (" << summary_.failed << " failed)";
  const std::string where = where_.empty() ? std::to_string(left.running.size()) + " running" : where_;
  std::cerr << ", " << where << ", " << format_duration(seconds_since(start_)) << " elapsed";
  if (const auto eta = estimate_remaining_s(finished_times_, left, cells_at_once_)) {
    std::cerr << ", ETA " << format_duration(*eta);
  }
  std::cerr << " | " << event << std::endl;
}

void CellBookkeeping::progress(const std::string& event) {
  last_line_at_ = Clock::now();
  if (!options_.quiet) progress_with(event, work_left());
}

void CellBookkeeping::heartbeat() {
  last_line_at_ = Clock::now();
  if (options_.quiet) return;
  std::string event = "running";
  const SuiteWorkLeft left = work_left();
  for (std::size_t i = 0; i < left.running.size(); ++i) {
    event += (i == 0 ? " " : ", ") + describe_running_cell(left.running[i]);
  }
  progress_with(event, left);  // the same look at the trainers for both
}

}  // namespace uavbench
