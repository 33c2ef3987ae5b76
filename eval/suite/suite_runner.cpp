#include "uavbench/eval/suite/suite_runner.hpp"

#include <algorithm>
#include <csignal>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

#include <fnmatch.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/count_of.hpp"
#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/cell_runner.hpp"
#include "uavbench/eval/suite/method_environment.hpp"
#include "uavbench/eval/suite/suite_backend.hpp"
#include "uavbench/eval/suite/suite_progress.hpp"

namespace uavbench {

namespace fs = std::filesystem;

namespace {

// The commit of the source tree this program was built from, and whether
// it had uncommitted changes: a suite's results name what made them.
nlohmann::json source_revision() {
  nlohmann::json revision = {{"commit", "unknown"}, {"dirty", nullptr}};
  const std::string git = std::string("git -C '") + UAVBENCH_SOURCE_DIR + "' ";
  auto capture = [](const std::string& command) {
    std::string text;
    if (FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r")) {
      char buffer[256];
      while (std::fgets(buffer, sizeof(buffer), pipe)) text += buffer;
      if (pclose(pipe) != 0) return std::string();
    }
    return text;
  };
  std::string commit = capture(git + "rev-parse HEAD");
  if (!commit.empty()) {
    commit.pop_back();
    revision["commit"] = commit;
    // Results the suites write (results/) are not the source that made them.
    revision["dirty"] = !capture(git + "status --porcelain --untracked-files=no -- . ':!results'").empty();
  }
  return revision;
}

// suite.json: one entry per run of the suite into this directory.
void record_session(const fs::path& out, const SuiteSpec& spec, const SuiteRunOptions& options) {
  nlohmann::json provenance = {{"suite", spec.name}, {"suite_file", spec.origin}, {"sessions", nlohmann::json::array()}};
  if (fs::exists(out / "suite.json")) {
    try {
      provenance = nlohmann::json::parse(read_file((out / "suite.json").string()));
    } catch (const nlohmann::json::exception&) {
      // An unreadable record is replaced, not fatal: the cells are the results.
    }
  }
  provenance["sessions"].push_back({{"started_at", utc_now()},
                                    {"program", options.program},
                                    {"source", source_revision()},
                                    {"backend", options.backend},
                                    {"jobs", options.jobs},
                                    {"resume", options.resume},
                                    {"only", options.only}});
  write_file_atomically((out / "suite.json").string(), provenance.dump(2) + "\n");
}

// Before anything is written: the output directory is usable and every cell
// kept by --resume is a finished cell (cell.json is written atomically, so
// an unreadable one was edited by hand) of the cell this suite file asks for.
void check_kept_cells(const SuiteSpec& spec, const std::vector<SuiteCell>& cells, const fs::path& out,
                      const SuiteRunOptions& options) {
  if (!options.resume && fs::exists(out / "cells") && !fs::is_empty(out / "cells")) {
    throw InputError(options.out + ": already holds a suite run; continue it with --resume or choose another --out");
  }
  for (const SuiteCell& cell : cells) {
    const fs::path cell_json = kCellRecordFile.in_cell(out / cell.dir);
    if (fs::exists(cell_json) && !nlohmann::json::accept(read_file(cell_json.string()))) {
      throw InputError(kCellRecordFile.in_cell(fs::path(options.out) / cell.dir).string() +
                       ": not valid JSON; delete that cell directory to recompute it");
    }
    std::optional<CellConfig> recorded = recorded_config(out / cell.dir);
    if (!recorded) continue;
    // Settings first, then (where the cell recorded one: older cells did
    // not) the digest of what it read.
    const std::optional<std::string> recorded_digest = std::exchange(recorded->inputs_digest, std::nullopt);
    const CellConfig wanted = method_config(*cell.method, cell.scene);
    const std::string where = (fs::path(options.out) / cell.dir).string();
    if (*recorded != wanted) {
      throw InputError(where + ": made with " + nlohmann::json(*recorded).dump() + ", but the suite now asks for " +
                       nlohmann::json(wanted).dump() + "; delete that cell directory to recompute it, or choose another --out");
    }
    if (recorded_digest && *recorded_digest != inputs_digest(spec, cell)) {
      throw InputError(where + ": its scene, vehicle or demonstration file changed since the cell was made " +
                       "(content digest differs); delete that cell directory to recompute it, or choose another --out");
    }
    // A further query file answers in a step of its own, so only that step is redone.
    if (const std::vector<std::string> changed = further_query_steps(spec, cell, out / cell.dir).changed; !changed.empty()) {
      std::string message = (fs::path(where) / changed.front()).string();
      message.append(": answered a query file other than the suite's file for it now (content digest differs); ")
          .append("delete that folder to answer the file again, or choose another --out");
      throw InputError(message);
    }
  }
}

bool matches(const std::string& pattern, const SuiteCell& cell) {
  return fnmatch(pattern.c_str(), cell_name(cell.dir).c_str(), FNM_PATHNAME) == 0;
}

// The first of `patterns` that matches the cell, or patterns.size().
std::size_t first_match(const std::vector<std::string>& patterns, const SuiteCell& cell) {
  const auto it = std::find_if(patterns.begin(), patterns.end(), [&](const std::string& p) { return matches(p, cell); });
  return static_cast<std::size_t>(it - patterns.begin());
}

bool matches_any(const std::vector<std::string>& patterns, const SuiteCell& cell) {
  return first_match(patterns, cell) < patterns.size();
}

// A pattern that selects nothing is a typo, not an empty run.
void check_selection(const std::vector<SuiteCell>& cells, const SuiteSpec& spec, const std::vector<std::string>& only) {
  for (const std::string& pattern : only) {
    if (std::none_of(cells.begin(), cells.end(), [&](const SuiteCell& cell) { return matches(pattern, cell); })) {
      throw InputError("--only '" + pattern + "': matches no cell of " + spec.origin + " (cells are named METHOD/SCENE/seed-K, e.g. " +
                       (cells.empty() ? std::string("sac/env1/seed-1") : cell_name(cells.front().dir)) + ")");
    }
  }
}

// The local backend: the pending cells, up to `jobs` worker processes at a
// time, each a fork that runs its cell.
class LocalPoolBackend : public SuiteBackend {
 public:
  std::string how(const SuiteRunOptions& options) const override { return std::to_string(options.jobs) + " at a time"; }

  void run(const SuiteSpec& spec, const SuiteRunOptions& options, const fs::path& out, CellBookkeeping& book,
           SuiteRunSummary& summary) override {
    while ((next_ < book.cells().size() && !stop_signal()) || !running_.empty()) {
      start_cells(spec, options, out, book);
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid < 0 && errno == EINTR) continue;
      if (pid < 0) break;
      if (pid == 0) {
        wait_a_little(options, book);
      } else {
        cell_ended(pid, status, out, book);
      }
    }
    if (stop_signal()) summary.interrupted = true;
  }

 private:
  // Fills the free workers with the next pending cells.
  void start_cells(const SuiteSpec& spec, const SuiteRunOptions& options, const fs::path& out, CellBookkeeping& book) {
    while (!stop_signal() && next_ < book.cells().size() && static_cast<int>(running_.size()) < std::max(1, options.jobs)) {
      const std::size_t index = next_++;
      const SuiteCell& cell = *book.cells()[index];
      const fs::path dir = out / cell.dir;
      const bool resume_training = prepare_cell_directory(cell, dir);
      const pid_t parent = getpid();
      const pid_t pid = fork();
      if (pid < 0) throw InputError("cannot start a worker process");
      if (pid == 0) {
        die_with_parent(parent);
        int code = 1;
        try {
          code = run_suite_cell(spec, cell, dir, options.program, resume_training, this_place("local"));
        } catch (const std::exception& e) {
          std::cerr << "uavbench: error: " << cell.dir << ": " << e.what() << std::endl;
        }
        std::cout.flush();
        _exit(code);
      }
      running_[pid] = index;
      book.started(index, resume_training);
    }
  }

  // No worker ended: pass a stop on, say now and then what runs, sleep.
  void wait_a_little(const SuiteRunOptions& options, CellBookkeeping& book) {
    // A SIGTERM sent to the suite alone must reach the trainers so that they
    // checkpoint and stop. A signal to the whole group (Ctrl-C) reaches them
    // twice this way, which a trainer takes for one stop.
    if (stop_signal() && !stop_passed_on_) {
      for (const auto& [child, index] : running_) kill(child, stop_signal());
      stop_passed_on_ = true;
    }
    if (options.progress_every_s > 0 && book.seconds_since_last_line() >= options.progress_every_s) book.heartbeat();
    usleep(100000);
  }

  // Exit code of a worker: 0 finished, 2 interrupted, else failed.
  void cell_ended(pid_t pid, int status, const fs::path& out, CellBookkeeping& book) {
    auto it = running_.find(pid);
    if (it == running_.end()) return;
    const std::size_t index = it->second;
    running_.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 2;
    if (code == 0) {
      book.finished(index);
    } else if (code == 2 || stop_signal()) {
      book.interrupted(index);
    } else {
      std::string reason = "failed";
      try {
        const CellRecord failed =
            nlohmann::json::parse(read_file(kCellFailedFile.in_cell(out / book.cells()[index]->dir).string())).get<CellRecord>();
        reason = failed.reason.value_or(reason);
      } catch (const std::exception&) {
      }
      book.failed(index, reason);
    }
  }

  std::map<pid_t, std::size_t> running_;  // worker -> its cell's index in the book
  std::size_t next_ = 0;
  bool stop_passed_on_ = false;
};

}  // namespace

std::unique_ptr<SuiteBackend> make_local_backend() { return std::make_unique<LocalPoolBackend>(); }

SuiteRunSummary run_suite(const SuiteSpec& spec, const SuiteRunOptions& options) {
  if (options.out.empty()) throw InputError("--out: empty; give a directory");
  const std::unique_ptr<SuiteBackend> backend = SuiteBackendRegistry::instance().find(options.backend).make();
  const fs::path out = fs::absolute(options.out);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  check_selection(cells, spec, options.only);  // before anything is written, --out itself included
  create_output_directory(out.string(), "--out");
  const DirectoryLock lock(out.string(), ".suite.lock", options.out, "suite");
  check_no_live_slurm_jobs(out, options.out);
  check_kept_cells(spec, cells, out, options);

  SuiteRunSummary summary;
  summary.cells = static_cast<int>(cells.size());
  std::vector<const SuiteCell*> pending;
  std::vector<FinishedCellTime> finished_times;
  for (const SuiteCell& cell : cells) {
    if (!is_complete(spec, cell, out)) {
      if (options.only.empty() || matches_any(options.only, cell)) {
        pending.push_back(&cell);
      } else {
        ++summary.not_selected;
      }
      continue;
    }
    ++summary.skipped;
    if (auto time = read_finished_cell_time(out / cell.dir)) finished_times.push_back(*time);
  }

  // The patterns' order is the order the cells are wanted in; within one
  // pattern, the suite's.
  std::stable_sort(pending.begin(), pending.end(), [&](const SuiteCell* a, const SuiteCell* b) {
    return first_match(options.only, *a) < first_match(options.only, *b);
  });

  // Announced once the output is known to be usable, so that bad input
  // stays a one-line error.
  if (!options.quiet) {
    // Methods with seeds or scenes of their own make fewer cells than the
    // product, and so do planners beside MuJoCo tasks.
    const bool every_seed = std::all_of(spec.methods.begin(), spec.methods.end(), [](const SuiteMethod& m) { return m.seeds.empty(); });
    const bool every_scene = std::all_of(spec.methods.begin(), spec.methods.end(), [](const SuiteMethod& m) { return m.scenes.empty(); });
    // Only planners skip scenes (a learner is refused one it cannot run).
    const bool planners_skip = std::any_of(spec.methods.begin(), spec.methods.end(), [&](const SuiteMethod& m) {
      return m.scenes.empty() && std::any_of(spec.scenes.begin(), spec.scenes.end(),
                                             [&](const std::string& scene) { return !method_can_run(m, scene); });
    });
    std::cerr << "suite " << spec.name << ": " << count_of(cells.size(), "cell") << " (" << count_of(spec.methods.size(), "method")
              << " x " << count_of(spec.scenes.size(), "scene") << " x " << count_of(spec.seeds.size(), "seed")
              << (every_seed ? "" : ", some methods on fewer seeds")
              << (every_scene ? "" : ", some methods on fewer scenes")
              << (planners_skip ? ", planners skip the MuJoCo scenes" : "") << "), "
              << backend->how(options)
              << ", into " << options.out;
    if (!options.only.empty()) {
      const auto selected = std::count_if(cells.begin(), cells.end(), [&](const SuiteCell& c) { return matches_any(options.only, c); });
      std::cerr << "; --only selects " << selected << " of them (" << pending.size() << " still to run)";
    }
    std::cerr << std::endl;
  }
  write_file_atomically((out / "suite.yaml").string(), read_file(spec.origin));
  record_session(out, spec, options);

  const StopSignals stop_signals;
  CellBookkeeping book(spec, options, out, std::move(pending), std::move(finished_times), summary);
  backend->run(spec, options, out, book, summary);
  return summary;
}

}  // namespace uavbench
