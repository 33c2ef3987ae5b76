#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_file.hpp"
#include "uavbench/eval/suite/suite_progress.hpp"

namespace uavbench {

struct SuiteRunOptions;
struct SuiteRunSummary;

// What every backend keeps of the cells it was given to run, by their
// index in that list: which have started and which have ended and how,
// counted into the run's summary, with the progress line on stderr. A
// backend only says what happened (suite_backend.hpp).
class CellBookkeeping {
 public:
  // `finished_times`: the cells finished before this run, for the ETA.
  CellBookkeeping(const SuiteSpec& spec, const SuiteRunOptions& options, const std::filesystem::path& out,
                  std::vector<const SuiteCell*> cells, std::vector<FinishedCellTime> finished_times,
                  SuiteRunSummary& summary);

  const std::vector<const SuiteCell*>& cells() const { return cells_; }
  bool ended(std::size_t cell) const { return state_[cell] == State::kEnded; }
  bool all_ended() const { return ended_ == cells_.size(); }

  // Each says so on the progress line ("started DIR", "finished DIR", ...).
  // A backend that cannot see a cell start (a queued Slurm task) never
  // calls started(): the cell counts as pending until it ends.
  void started(std::size_t cell, bool resumed);
  void finished(std::size_t cell);                             // it left cell.json
  void failed(std::size_t cell, const std::string& reason);    // recorded in the summary
  void interrupted(std::size_t cell);                          // stopped by a signal; --resume continues it

  // Between events, now and then: "running" and what the started cells
  // are at (a learning cell is silent for tens of minutes otherwise).
  void heartbeat();
  double seconds_since_last_line() const;

  // The line's middle part and the cells at once for the ETA are the
  // backend's to say ("2 running", "1 running and 3 queued in Slurm job 7").
  void set_where(std::string where, int cells_at_once);

 private:
  enum class State { kPending, kStarted, kEnded };
  void mark_ended(std::size_t cell);
  SuiteWorkLeft work_left() const;
  void progress(const std::string& event);
  void progress_with(const std::string& event, const SuiteWorkLeft& left);

  const SuiteSpec& spec_;
  const SuiteRunOptions& options_;
  const std::filesystem::path out_;
  const std::vector<const SuiteCell*> cells_;
  std::vector<State> state_;
  std::vector<std::chrono::steady_clock::time_point> started_at_;
  std::size_t ended_ = 0;
  std::vector<FinishedCellTime> finished_times_;  // for the ETA: every finished cell, earlier runs too
  SuiteRunSummary& summary_;
  std::string where_;
  int cells_at_once_ = 1;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_line_at_ = std::chrono::steady_clock::now();
};

}  // namespace uavbench
