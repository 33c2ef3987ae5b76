#include "uavbench/eval/suite/suite_runner.hpp"

#include <csignal>
#include <ctime>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/cell_steps.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/suite/suite_progress.hpp"
#include "uavbench/rl/binary_io.hpp"
#include "uavbench/rl/demonstration.hpp"

namespace uavbench {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;
void remember_signal(int signal) { g_stop_signal = signal; }

// The steps of one cell, as the command-line contract defines them
// (docs/cli.md, "A suite's cell files").
// `resume_training` continues a checkpointed training run left by an
// interrupted suite instead of starting it over.
std::vector<CellStep> cell_steps(const SuiteSpec& spec, const SuiteCell& cell, bool resume_training) {
  const SuiteMethod& m = *cell.method;
  const std::string scene = resolve_suite_scene(spec, cell.scene);
  const bool learner = m.kind == SuiteMethod::Kind::kLearner;
  std::vector<CellStep> steps;
  if (learner) {
    steps.push_back({"train", TrainStep{m.name, scene, m.episodes, cell.seed, resume_training, m.settings, m.demonstrations}, "train/path.csv"});
  } else {
    steps.push_back({"plan", PlanStep{m.name, scene, m.time_limit_s, cell.seed, m.settings}, "plan/path.csv"});
  }
  steps.push_back({"eval", EvalStep{learner, scene, spec.vehicle_file}, "eval/summary.json"});
  return steps;
}

// A process that outlives its parent would run on unwatched, hold the
// suite's lock and race a resumed suite in the same cell: each worker and
// step is sent SIGTERM when its parent dies (SIGKILL included), which makes
// a trainer checkpoint and stop. `parent` closes the race of a parent that
// died before the request.
void die_with_parent(pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(2);
}

// Runs argv in `dir` with stdout and stderr to `log`; returns the wait status.
int run_process(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& log) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    die_with_parent(parent);
    if (chdir(dir.c_str()) != 0) _exit(126);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    // One math thread per process: the suite parallelises over cells.
    setenv("OMP_NUM_THREADS", "1", 1);
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  bool passed_on = false;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
    // The suite stops its workers with SIGTERM; a worker passes it on to
    // the step it waits for, so that a trainer checkpoints and stops.
    if (g_stop_signal && !passed_on) {
      kill(pid, g_stop_signal);
      passed_on = true;
    }
  }
  return status;
}

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// What a cell's result depends on besides scene and seed: a cell made
// with other settings is not this suite's cell.
CellConfig method_config(const SuiteMethod& m) {
  CellConfig config{m.name, m.settings, std::nullopt, std::nullopt, m.demonstrations, std::nullopt};
  if (m.kind == SuiteMethod::Kind::kLearner) {
    config.episodes = m.episodes;
  } else {
    config.time_limit_s = m.time_limit_s;
  }
  return config;
}

// A digest of every file a cell reads besides the program: the scene as
// loaded (a built-in one too: a new build may change it), the vehicle file
// and demonstration files.
std::string inputs_digest(const SuiteSpec& spec, const SuiteCell& cell) {
  std::string contents = scene_to_yaml(load_scene(resolve_suite_scene(spec, cell.scene)));
  contents += '\0';
  if (!spec.vehicle_file.empty()) contents += read_file(spec.vehicle_file);
  for (const std::string& demonstration : cell.method->demonstrations) {
    contents += '\0';
    if (!rl::parse_demonstration_source(demonstration).from_planner()) contents += read_file(demonstration);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(rl::fnv1a64(contents.data(), contents.size())));
  return hex;
}

CellConfig cell_config(const SuiteSpec& spec, const SuiteCell& cell) {
  CellConfig config = method_config(*cell.method);
  config.inputs_digest = inputs_digest(spec, cell);
  return config;
}

// The configuration an existing cell directory was made with: config.json
// (written when the cell starts), else read back from the command line in
// an older cell.json; nullopt when it cannot be known.
std::optional<CellConfig> recorded_config(const fs::path& dir) {
  try {
    if (fs::exists(dir / "config.json")) {
      return nlohmann::json::parse(read_file((dir / "config.json").string())).get<CellConfig>();
    }
    if (!fs::exists(dir / "cell.json")) return std::nullopt;
    return config_from_recorded_steps(nlohmann::json::parse(read_file((dir / "cell.json").string())).get<CellRecord>());
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable: the cell is re-run or kept as before, not judged
  }
}

// The body of a cell's worker process: runs the steps in order and writes
// cell.json last. Exit code 0 = finished, 1 = failed, 2 = interrupted.
int run_cell(const SuiteSpec& spec, const SuiteCell& cell, const fs::path& dir, const std::string& program,
             bool resume_training) {
  CellRecord record;
  record.method = cell.method->label;
  record.kind = cell.method->kind == SuiteMethod::Kind::kLearner ? "learner" : "planner";
  record.name = cell.method->name;
  record.scene = cell.scene;
  record.scene_ref = resolve_suite_scene(spec, cell.scene);  // what load_scene() takes
  record.seed = cell.seed;
  record.method_index = cell.method_index;
  record.scene_index = cell.scene_index;
  record.status = "finished";
  record.resumed_training = resume_training;
  record.config = cell_config(spec, cell);
  if (!resume_training) write_file_atomically((dir / "config.json").string(), cell_file_text(*record.config));
  for (const CellStep& step : cell_steps(spec, cell, resume_training)) {
    const std::vector<std::string> argv = step_argv(program, step);
    const auto start = Clock::now();
    const int status = run_process(argv, dir, dir / (step.name + ".log"));
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)) return 2;
    const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    record.steps.push_back({step.name, argv, exit_code, wall});
    if (g_stop_signal) return 2;
    // A planner without an exact solution exits non-zero by contract yet
    // still reports: an approximate path is scored like any other, and no
    // path at all is a result (an unsuccessful cell), not a harness failure.
    const bool planner_reported = step.name == "plan" && fs::exists(dir / "plan" / "run.json");
    const bool has_output = fs::exists(dir / step.required_output);
    if (planner_reported && !has_output) {
      record.status = "no_path";
      break;
    }
    if (!has_output || (exit_code != 0 && !planner_reported)) {
      record.status = "failed";
      record.reason = step.name + " exited " + std::to_string(exit_code) + ": " + last_line(dir / (step.name + ".log"));
      write_file_atomically((dir / "failed.json").string(), cell_file_text(record));
      return 1;
    }
  }
  write_file_atomically((dir / "cell.json").string(), cell_file_text(record));
  return 0;
}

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

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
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
                                    {"jobs", options.jobs},
                                    {"resume", options.resume}});
  write_file_atomically((out / "suite.json").string(), provenance.dump(2) + "\n");
}

std::string format_duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  std::ostringstream out;
  if (s >= 3600) out << s / 3600 << "h";
  if (s >= 60) out << (s % 3600) / 60 << "m";
  out << s % 60 << "s";
  return out.str();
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
    const fs::path cell_json = out / cell.dir / "cell.json";
    if (fs::exists(cell_json) && !nlohmann::json::accept(read_file(cell_json.string()))) {
      throw InputError((fs::path(options.out) / cell.dir / "cell.json").string() +
                       ": not valid JSON; delete that cell directory to recompute it");
    }
    std::optional<CellConfig> recorded = recorded_config(out / cell.dir);
    if (!recorded) continue;
    // Settings first, then (where the cell recorded one: older cells did
    // not) the digest of what it read.
    const std::optional<std::string> recorded_digest = std::exchange(recorded->inputs_digest, std::nullopt);
    const CellConfig wanted = method_config(*cell.method);
    const std::string where = (fs::path(options.out) / cell.dir).string();
    if (*recorded != wanted) {
      throw InputError(where + ": made with " + nlohmann::json(*recorded).dump() + ", but the suite now asks for " +
                       nlohmann::json(wanted).dump() + "; delete that cell directory to recompute it, or choose another --out");
    }
    if (recorded_digest && *recorded_digest != inputs_digest(spec, cell)) {
      throw InputError(where + ": its scene, vehicle or demonstration file changed since the cell was made " +
                       "(content digest differs); delete that cell directory to recompute it, or choose another --out");
    }
  }
}

bool is_learner(const SuiteCell& cell) { return cell.method->kind == SuiteMethod::Kind::kLearner; }
bool is_finished(const fs::path& out, const SuiteCell& cell) { return fs::exists(out / cell.dir / "cell.json"); }

// SIGINT and SIGTERM only raise g_stop_signal while the suite runs; the
// handlers before are put back after.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = remember_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Runs the pending cells, up to `jobs` worker processes at a time, and
// tells on stderr how the suite is doing.
class CellScheduler {
 public:
  CellScheduler(const SuiteSpec& spec, const SuiteRunOptions& options, const fs::path& out,
                std::vector<const SuiteCell*> pending, std::vector<FinishedCellTime> finished_times,
                SuiteRunSummary* summary)
      : spec_(spec), options_(options), out_(out), pending_(std::move(pending)),
        finished_times_(std::move(finished_times)), summary_(*summary) {}

  void run() {
    while ((next_ < pending_.size() && !g_stop_signal) || !running_.empty()) {
      start_cells();
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid < 0 && errno == EINTR) continue;
      if (pid < 0) break;
      if (pid == 0) {
        wait_a_little();
      } else {
        cell_ended(pid, status);
      }
    }
    if (g_stop_signal) summary_.interrupted = true;
  }

 private:
  struct Running {
    const SuiteCell* cell;
    Clock::time_point started;
  };

  // Fills the free workers with the next pending cells.
  void start_cells() {
    while (!g_stop_signal && next_ < pending_.size() && static_cast<int>(running_.size()) < std::max(1, options_.jobs)) {
      const SuiteCell& cell = *pending_[next_++];
      const fs::path dir = out_ / cell.dir;
      // An unfinished earlier attempt starts over, except a training run
      // that left a checkpoint: that one continues where it stopped.
      const bool resume_training = is_learner(cell) && fs::exists(dir / "train" / "training_state.bin");
      std::error_code ec;
      if (!resume_training) fs::remove_all(dir, ec);
      fs::create_directories(dir, ec);
      if (ec) throw InputError((out_ / cell.dir).string() + ": cannot create: " + ec.message());
      const pid_t parent = getpid();
      const pid_t pid = fork();
      if (pid < 0) throw InputError("cannot start a worker process");
      if (pid == 0) {
        die_with_parent(parent);
        int code = 1;
        try {
          code = run_cell(spec_, cell, dir, options_.program, resume_training);
        } catch (const std::exception& e) {
          std::cerr << "uavbench: error: " << cell.dir << ": " << e.what() << std::endl;
        }
        std::cout.flush();
        _exit(code);
      }
      running_[pid] = {&cell, Clock::now()};
      last_line_at_ = Clock::now();
      progress((resume_training ? "resumed " : "started ") + cell.dir);
    }
  }

  // No worker ended: pass a stop on, say now and then what runs, sleep.
  void wait_a_little() {
    // Ctrl-C reaches the workers through the terminal; a SIGTERM sent to
    // the suite alone is passed on so that trainers checkpoint and stop.
    if (g_stop_signal && !stop_passed_on_) {
      for (const auto& [child, run] : running_) kill(child, g_stop_signal);
      stop_passed_on_ = true;
    }
    if (options_.progress_every_s > 0 && seconds_since(last_line_at_) >= options_.progress_every_s) {
      heartbeat();
      last_line_at_ = Clock::now();
    }
    usleep(100000);
  }

  // Exit code of a worker: 0 finished, 2 interrupted, else failed.
  void cell_ended(pid_t pid, int status) {
    auto it = running_.find(pid);
    if (it == running_.end()) return;
    const SuiteCell& cell = *it->second.cell;
    running_.erase(it);
    last_line_at_ = Clock::now();
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 2;
    if (code == 0) {
      ++summary_.finished;
      if (auto time = read_finished_cell_time(out_ / cell.dir)) finished_times_.push_back(*time);
      progress("finished " + cell.dir);
    } else if (code == 2 || g_stop_signal) {
      summary_.interrupted = true;
      progress("interrupted " + cell.dir);
    } else {
      ++summary_.failed;
      std::string reason = "failed";
      try {
        const CellRecord failed =
            nlohmann::json::parse(read_file((out_ / cell.dir / "failed.json").string())).get<CellRecord>();
        reason = failed.reason.value_or(reason);
      } catch (const std::exception&) {
      }
      summary_.failed_cells.push_back(cell.dir + ": " + reason);
      progress("FAILED " + cell.dir + ": " + reason);
    }
  }

  SuiteWorkLeft work_left() const {
    SuiteWorkLeft left;
    for (std::size_t i = next_; i < pending_.size(); ++i) {
      left.pending.push_back({is_learner(*pending_[i]), pending_[i]->method->episodes});
    }
    for (const auto& [pid, run] : running_) {
      RunningCellProgress cell;
      cell.dir = run.cell->dir;
      cell.learner = is_learner(*run.cell);
      cell.episodes = run.cell->method->episodes;
      cell.elapsed_s = seconds_since(run.started);
      if (cell.learner) read_training_progress(out_ / run.cell->dir, cell);
      left.running.push_back(cell);
    }
    return left;
  }

  // Its callers skip it when quiet, before reading the trainers' files.
  void progress_with(const std::string& event, const SuiteWorkLeft& left) const {
    const int done = summary_.finished + summary_.failed;
    std::cerr << "suite " << spec_.name << ": " << summary_.skipped + done << "/" << summary_.cells << " cells";
    if (summary_.failed) std::cerr << " (" << summary_.failed << " failed)";
    std::cerr << ", " << running_.size() << " running, " << format_duration(seconds_since(start_)) << " elapsed";
    if (const auto eta = estimate_remaining_s(finished_times_, left, options_.jobs)) {
      std::cerr << ", ETA " << format_duration(*eta);
    }
    std::cerr << " | " << event << std::endl;
  }

  void progress(const std::string& event) const {
    if (!options_.quiet) progress_with(event, work_left());
  }

  // Between events, a line now and then on what the running cells are at:
  // a learning cell is silent for tens of minutes otherwise.
  void heartbeat() const {
    if (options_.quiet) return;
    std::string event = "running";
    const SuiteWorkLeft left = work_left();
    for (std::size_t i = 0; i < left.running.size(); ++i) {
      event += (i == 0 ? " " : ", ") + describe_running_cell(left.running[i]);
    }
    progress_with(event, left);  // the same look at the trainers for both
  }

  const SuiteSpec& spec_;
  const SuiteRunOptions& options_;
  const fs::path out_;
  const std::vector<const SuiteCell*> pending_;
  std::vector<FinishedCellTime> finished_times_;  // for the ETA: every finished cell, earlier runs too
  SuiteRunSummary& summary_;
  std::map<pid_t, Running> running_;
  std::size_t next_ = 0;
  const Clock::time_point start_ = Clock::now();
  Clock::time_point last_line_at_ = Clock::now();
  bool stop_passed_on_ = false;
};

}  // namespace

SuiteRunSummary run_suite(const SuiteSpec& spec, const SuiteRunOptions& options) {
  if (options.out.empty()) throw InputError("--out: empty; give a directory");
  const fs::path out = fs::absolute(options.out);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  create_output_directory(out.string(), "--out");
  const DirectoryLock lock(out.string(), ".suite.lock", options.out, "suite");
  check_kept_cells(spec, cells, out, options);

  // Announced once the output is known to be usable, so that bad input
  // stays a one-line error.
  if (!options.quiet) {
    std::cerr << "suite " << spec.name << ": " << cells.size() << " cells (" << spec.methods.size() << " methods x "
              << spec.scenes.size() << " scenes x " << spec.seeds.size() << " seeds), " << options.jobs
              << " at a time, into " << options.out << std::endl;
  }
  write_file_atomically((out / "suite.yaml").string(), read_file(spec.origin));
  record_session(out, spec, options);

  SuiteRunSummary summary;
  summary.cells = static_cast<int>(cells.size());
  std::vector<const SuiteCell*> pending;
  std::vector<FinishedCellTime> finished_times;
  for (const SuiteCell& cell : cells) {
    if (!is_finished(out, cell)) {
      pending.push_back(&cell);
      continue;
    }
    ++summary.skipped;
    if (auto time = read_finished_cell_time(out / cell.dir)) finished_times.push_back(*time);
  }

  const StopSignals stop_signals;
  CellScheduler(spec, options, out, std::move(pending), std::move(finished_times), &summary).run();
  return summary;
}

}  // namespace uavbench
