#include "uavbench/eval/suite/cell_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/suite/cell_steps.hpp"
#include "uavbench/eval/suite/method_environment.hpp"
#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/eval/queries/demonstration_library.hpp"
#include "uavbench/rl/training/demonstration.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"

namespace uavbench {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;
void remember_signal(int signal) { g_stop_signal = signal; }

// FNV-1a of `contents`, as 16 hex digits.
std::string hex_digest(const std::string& contents) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(rl::fnv1a64(contents.data(), contents.size())));
  return hex;
}

// The steps of one cell, as the command-line contract defines them
// (docs/cli.md, "A suite's cell files").
// `resume_training` continues a checkpointed training run left by an
// interrupted suite instead of starting it over.
std::vector<CellStep> cell_steps(const SuiteSpec& spec, const SuiteCell& cell, bool resume_training) {
  const SuiteMethod& m = *cell.method;
  const std::string scene = resolve_suite_scene(spec, cell.scene);
  const bool learner = m.kind == SuiteMethod::Kind::kLearner;
  std::vector<CellStep> steps;
  // A MuJoCo task has no path to replay or track and no queries: training
  // is the cell. Its required output is evals.csv, what the report reads; a
  // killed run continues from train/training_state.bin like a UAV one.
  if (!rl::environment_kind_traits(cell.scene).uav_scene) {
    steps.push_back({kTrainStep, TrainStep{m.name, scene, 0, cell.seed, resume_training, m.settings, {}, m.steps}, kTrainEvalsFile.in_cell_text()});
    return steps;
  }
  if (learner) {
    steps.push_back({kTrainStep, TrainStep{m.name, scene, m.episodes, cell.seed, resume_training, m.settings, m.demonstrations, 0}, kTrainPathFile.in_cell_text()});
  } else {
    steps.push_back({kPlanStep, PlanStep{m.name, scene, m.time_limit_s, cell.seed, m.settings}, kPlanPathFile.in_cell_text()});
  }
  steps.push_back({kEvalStep, EvalStep{learner, scene, spec.vehicle_file}, kEvalSummaryFile.in_cell_text()});
  if (const auto queries = spec.queries.find(cell.scene); queries != spec.queries.end()) {
    const PlanStep planner{m.name, scene, m.time_limit_s, cell.seed, m.settings};
    // The same queries once more with the fallback: the policy alone stays
    // in queries/, as every learner's, and the pair is the comparison.
    // Each further file of the scene likewise, into its own folders.
    for (std::size_t k = 0; k < queries->second.size(); ++k) {
      const std::string& file = queries->second[k];
      const std::optional<std::string> digest = k == 0 ? std::nullopt : std::optional(hex_digest(read_file(file)));
      for (const bool fallback : {false, true}) {
        if (fallback && m.fallback.empty()) continue;
        const QueriesStepFiles files = queries_step_files(k + 1, fallback);
        steps.push_back({files.step,
                         QueriesStep{learner, scene, file, spec.vehicle_file, planner, fallback ? m.fallback : "", k + 1},
                         files.summary({}).generic_string(), digest});
      }
    }
  }
  return steps;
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
    // The suite stops its workers with SIGTERM (so does Slurm at a task's
    // time limit); a worker passes it on to the step it waits for, so that
    // a trainer checkpoints and stops.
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

CellConfig cell_config(const SuiteSpec& spec, const SuiteCell& cell) {
  CellConfig config = method_config(*cell.method, cell.scene);
  config.inputs_digest = inputs_digest(spec, cell);
  return config;
}

std::string getenv_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

}  // namespace

CellConfig method_config(const SuiteMethod& m, const std::string& scene) {
  CellConfig config{m.name, m.settings, std::nullopt, std::nullopt, m.demonstrations, std::nullopt, std::nullopt, m.fallback};
  const LearnerBudget budget = learner_budget(m, scene);
  if (budget.steps > 0) {
    config.steps = budget.steps;
  } else if (m.kind == SuiteMethod::Kind::kLearner) {
    config.episodes = budget.episodes;
  } else {
    config.time_limit_s = m.time_limit_s;
  }
  return config;
}

std::string inputs_digest(const SuiteSpec& spec, const SuiteCell& cell) {
  // A MuJoCo cell reads its task's model (built into the program, which a
  // new build may change) and nothing else: no vehicle, queries or demonstrations.
  if (!rl::environment_kind_traits(cell.scene).uav_scene) {
    return hex_digest(cell.scene + '\0' + rl::locomotion_model_xml(cell.scene));
  }
  std::string contents = scene_to_yaml(load_scene(resolve_suite_scene(spec, cell.scene)));
  contents += '\0';
  if (!spec.vehicle_file.empty()) contents += read_file(spec.vehicle_file);
  // Only a scene with queries adds them, so older cells keep their digest.
  if (const auto queries = spec.queries.find(cell.scene); queries != spec.queries.end()) {
    contents += '\0';
    contents += read_file(queries->second.front());
  }
  for (const std::string& demonstration : cell.method->demonstrations) {
    contents += '\0';
    const rl::DemonstrationSource source = rl::parse_demonstration_source(demonstration);
    // A library: its manifest and every entry, so that a library grown
    // since (or rebuilt) is another input.
    if (source.from_library()) {
      contents += eval::library_manifest_text(eval::read_library_manifest(source.library));
      contents += eval::library_entries_csv(eval::read_library_entries(source.library, source.library_entries));
    } else if (!source.from_planner()) {
      contents += read_file(demonstration);
    }
  }
  return hex_digest(contents);
}

std::optional<CellConfig> recorded_config(const fs::path& dir) {
  try {
    if (fs::exists(kCellConfigFile.in_cell(dir))) {
      return nlohmann::json::parse(read_file(kCellConfigFile.in_cell(dir).string())).get<CellConfig>();
    }
    if (!fs::exists(kCellRecordFile.in_cell(dir))) return std::nullopt;
    return config_from_recorded_steps(nlohmann::json::parse(read_file(kCellRecordFile.in_cell(dir).string())).get<CellRecord>());
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable: the cell is re-run or kept as before, not judged
  }
}

bool is_learner(const SuiteCell& cell) { return cell.method->kind == SuiteMethod::Kind::kLearner; }
bool is_finished(const fs::path& out, const SuiteCell& cell) { return fs::exists(kCellRecordFile.in_cell(out / cell.dir)); }

bool prepare_cell_directory(const SuiteCell& cell, const fs::path& dir) {
  const bool resume_training = is_learner(cell) && fs::exists(kTrainStateFile.in_cell(dir));
  std::error_code ec;
  // A finished cell runs only the steps of query files added since
  // (run_suite_cell): it is kept, never started over.
  if (fs::exists(kCellRecordFile.in_cell(dir))) {
    fs::remove(kCellFailedFile.in_cell(dir), ec);
    return false;
  }
  if (resume_training) {
    fs::remove(kCellFailedFile.in_cell(dir), ec);  // the failure of the attempt that left the checkpoint
  } else {
    fs::remove_all(dir, ec);
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create: " + ec.message());
  return resume_training;
}

CellPlace this_place(const std::string& backend) {
  CellPlace place;
  place.backend = backend;
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) == 0) place.host = host;
  if (backend == "slurm") {
    place.slurm_job_id = getenv_or("SLURM_ARRAY_JOB_ID", getenv_or("SLURM_JOB_ID", "unknown"));
    const std::string task = getenv_or("SLURM_ARRAY_TASK_ID", "");
    if (!task.empty()) place.slurm_task_id = std::atoi(task.c_str());
  }
  return place;
}

CellRecord cell_record(const SuiteSpec& spec, const SuiteCell& cell, const std::string& status) {
  CellRecord record;
  record.method = cell.method->label;
  record.kind = is_learner(cell) ? "learner" : "planner";
  record.name = cell.method->name;
  record.scene = cell.scene;
  record.scene_ref = resolve_suite_scene(spec, cell.scene);  // what load_scene() takes
  record.seed = cell.seed;
  record.method_index = cell.method_index;
  record.scene_index = cell.scene_index;
  record.status = status;
  return record;
}

namespace {

// Runs one step of the cell in `dir` and appends its record; its exit
// code, or nullopt when a signal stopped it.
std::optional<int> run_step(const CellStep& step, const std::string& program, const fs::path& dir, CellRecord* record) {
  const std::vector<std::string> argv = step_argv(program, step);
  const auto start = Clock::now();
  const int status = run_process(argv, dir, dir / (step.name + ".log"));
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)) return std::nullopt;
  const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  record->steps.push_back({step.name, argv, exit_code, wall, step.inputs_digest});
  if (g_stop_signal) return std::nullopt;
  return exit_code;
}

int fail_cell(CellRecord record, const CellStep& step, int exit_code, const fs::path& dir) {
  record.status = "failed";
  record.reason = step.name + " exited " + std::to_string(exit_code) + ": " + last_line(dir / (step.name + ".log"));
  write_file_atomically(kCellFailedFile.in_cell(dir).string(), cell_file_text(record));
  return 1;
}

// A finished cell whose scene has gained query files since: only their
// steps run, each from an empty folder, and cell.json gains their records;
// the rest of the cell stays as it was.
int complete_finished_cell(const SuiteSpec& spec, const SuiteCell& cell, const fs::path& dir, const std::string& program) {
  CellRecord record = read_cell_record<CellRecord>(kCellRecordFile.in_cell(dir));
  const std::vector<std::string> to_run = further_query_steps(spec, cell, dir).to_run;
  for (const CellStep& step : cell_steps(spec, cell, false)) {
    if (std::find(to_run.begin(), to_run.end(), step.name) == to_run.end()) continue;
    std::error_code ec;
    fs::remove_all(dir / step.name, ec);  // what an interrupted attempt left
    std::erase_if(record.steps, [&](const CellStepRecord& s) { return s.step == step.name; });
    const std::optional<int> exit_code = run_step(step, program, dir, &record);
    if (!exit_code) return 2;
    if (*exit_code != 0 || !fs::exists(dir / step.required_output)) return fail_cell(record, step, *exit_code, dir);
  }
  write_file_atomically(kCellRecordFile.in_cell(dir).string(), cell_file_text(record));
  return 0;
}

}  // namespace

FurtherQuerySteps further_query_steps(const SuiteSpec& spec, const SuiteCell& cell, const fs::path& dir) {
  FurtherQuerySteps further;
  if (!fs::exists(kCellRecordFile.in_cell(dir))) return further;
  const CellRecord record = read_cell_record<CellRecord>(kCellRecordFile.in_cell(dir));
  for (const CellStep& step : cell_steps(spec, cell, false)) {
    if (!step.inputs_digest) continue;  // the cell's own steps: kept with the cell
    const auto recorded = std::find_if(record.steps.rbegin(), record.steps.rend(),
                                       [&](const CellStepRecord& s) { return s.step == step.name; });
    const bool answered = recorded != record.steps.rend() && recorded->exit_code == 0 && fs::exists(dir / step.required_output);
    if (!answered) {
      further.to_run.push_back(step.name);
    } else if (recorded->inputs_digest != step.inputs_digest) {
      further.changed.push_back(step.name);
    }
  }
  return further;
}

bool is_complete(const SuiteSpec& spec, const SuiteCell& cell, const fs::path& out) {
  return is_finished(out, cell) && further_query_steps(spec, cell, out / cell.dir).to_run.empty();
}

int run_suite_cell(const SuiteSpec& spec, const SuiteCell& cell, const fs::path& dir, const std::string& program,
                   bool resume_training, const CellPlace& place) {
  if (fs::exists(kCellRecordFile.in_cell(dir))) return complete_finished_cell(spec, cell, dir, program);
  CellRecord record = cell_record(spec, cell, "finished");
  record.resumed_training = resume_training;
  record.config = cell_config(spec, cell);
  record.ran_on = place;
  if (!resume_training) write_file_atomically(kCellConfigFile.in_cell(dir).string(), cell_file_text(*record.config));
  const std::vector<CellStep> steps = cell_steps(spec, cell, resume_training);
  bool skip_eval = false;  // the planner found no path to evaluate
  for (const CellStep& step : steps) {
    if (skip_eval && step.name == kEvalStep) continue;
    const std::optional<int> exit_code = run_step(step, program, dir, &record);
    if (!exit_code) return 2;
    // A planner without an exact solution exits non-zero by contract yet
    // still reports: an approximate path is scored like any other, and no
    // path at all is a result (an unsuccessful cell), not a harness failure.
    const bool planner_reported = step.name == kPlanStep && fs::exists(kPlanRunFile.in_cell(dir));
    const bool has_output = fs::exists(dir / step.required_output);
    if (planner_reported && !has_output) {
      record.status = "no_path";
      // Nothing to evaluate; the queries, if any, are planned all the same.
      if (!std::holds_alternative<QueriesStep>(steps.back().command)) break;
      skip_eval = true;
      continue;
    }
    if (!has_output || (*exit_code != 0 && !planner_reported)) return fail_cell(record, step, *exit_code, dir);
  }
  write_file_atomically(kCellRecordFile.in_cell(dir).string(), cell_file_text(record));
  return 0;
}

// A process that outlives its parent would run on unwatched, hold the
// suite's lock and race a resumed suite in the same cell: each worker and
// step is sent SIGTERM when its parent dies (SIGKILL included), which makes
// a trainer checkpoint and stop. `parent` closes the race of a parent that
// died before the request.
void die_with_parent(int parent) {
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(2);
}

StopSignals::StopSignals() {
  g_stop_signal = 0;
  struct sigaction action {};
  action.sa_handler = remember_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int stop_signal() { return g_stop_signal; }
void clear_stop_signal() { g_stop_signal = 0; }

}  // namespace uavbench
