#include "uavbench/eval/suite/slurm_backend.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/subprocess.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/suite/cell_runner.hpp"
#include "uavbench/eval/suite/method_environment.hpp"
#include "uavbench/eval/suite/suite_backend.hpp"
#include "uavbench/eval/suite/suite_runner.hpp"

namespace uavbench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {


std::string first_line(const std::string& text) {
  const std::size_t start = text.find_first_not_of(" \n");
  if (start == std::string::npos) return "";
  return text.substr(start, text.find('\n', start) - start);
}

// A Slurm command, or an InputError naming it and what it said.
std::string slurm(const std::vector<std::string>& argv) {
  const CommandOutput r = run_command(argv);
  if (r.exit_code == 127 && r.err.empty()) {
    throw InputError(argv[0] + ": not found on PATH; --backend slurm needs Slurm's commands (sbatch, squeue, scontrol)");
  }
  if (r.exit_code != 0) {
    throw InputError(argv[0] + " exited " + std::to_string(r.exit_code) + ": " + first_line(r.err + "\n" + r.out));
  }
  return r.out;
}

}  // namespace

std::optional<int> slurm_time_minutes(const std::string& text) {
  std::vector<long> parts;
  long days = 0;
  std::string rest = text;
  const std::size_t dash = text.find('-');
  auto number = [](const std::string& s) -> std::optional<long> {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    return std::stol(s);
  };
  if (dash != std::string::npos) {
    const auto d = number(text.substr(0, dash));
    if (!d) return std::nullopt;
    days = *d;
    rest = text.substr(dash + 1);
  }
  std::stringstream in(rest);
  std::string part;
  while (std::getline(in, part, ':')) {
    const auto n = number(part);
    if (!n) return std::nullopt;
    parts.push_back(*n);
  }
  if (parts.empty() || parts.size() > 3 || rest.back() == ':') return std::nullopt;
  long seconds = 0;
  if (dash != std::string::npos) {  // D-H, D-H:M, D-H:M:S
    seconds = parts[0] * 3600 + (parts.size() > 1 ? parts[1] * 60 : 0) + (parts.size() > 2 ? parts[2] : 0);
  } else if (parts.size() == 1) {  // M
    seconds = parts[0] * 60;
  } else if (parts.size() == 2) {  // M:S
    seconds = parts[0] * 60 + parts[1];
  } else {  // H:M:S
    seconds = parts[0] * 3600 + parts[1] * 60 + parts[2];
  }
  seconds += days * 86400;
  if (seconds <= 0) return std::nullopt;
  return static_cast<int>((seconds + 59) / 60);
}

namespace {

// "KEY=VALUE" fields of one `scontrol -o show job` line.
std::map<std::string, std::string> scontrol_fields(const std::string& line) {
  std::map<std::string, std::string> fields;
  std::stringstream in(line);
  std::string word;
  while (in >> word) {
    const std::size_t eq = word.find('=');
    if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return fields;
}

// Why each task of `job` that Slurm still remembers ended, by task id:
// "TIMEOUT (reason TimeLimit, exit code 0:15)".
std::map<int, std::string> ended_task_states(const std::string& job) {
  std::map<int, std::string> states;
  const CommandOutput r = run_command({"scontrol", "-o", "show", "job", job});
  if (r.exit_code != 0) return states;  // forgotten (MinJobAge): the caller says so
  std::stringstream in(r.out);
  std::string line;
  while (std::getline(in, line)) {
    auto fields = scontrol_fields(line);
    if (!fields.count("ArrayTaskId") || fields["ArrayTaskId"].find_first_not_of("0123456789") != std::string::npos) continue;
    states[std::stoi(fields["ArrayTaskId"])] =
        fields["JobState"] + " (reason " + fields["Reason"] + ", exit code " + fields["ExitCode"] + ")";
  }
  return states;
}

// The submissions made into `out`: slurm/jobs.json.
json read_jobs(const fs::path& out) {
  const fs::path file = out / "slurm" / "jobs.json";
  if (!fs::exists(file)) return {{"submissions", json::array()}};
  try {
    json jobs = json::parse(read_file(file.string()));
    if (jobs.contains("submissions") && jobs["submissions"].is_array()) return jobs;
  } catch (const json::exception&) {
  }
  throw InputError(file.string() + ": not a record of Slurm submissions; delete it if no job of this suite is queued");
}

// A submitted array, watched until every task has left a result or left
// the queue; task i is the book's cell i.
class SlurmWatch {
 public:
  SlurmWatch(const SuiteSpec& spec, const SuiteRunOptions& options, const fs::path& out, std::string job,
             CellBookkeeping& book, SuiteRunSummary& summary)
      : spec_(spec), options_(options), out_(out), job_(std::move(job)), book_(book), summary_(summary) {
    say_where();
  }

  void run() {
    int squeue_failures = 0;
    while (!book_.all_ended()) {
      if (stop_signal()) {
        stop_waiting();
        return;
      }
      const CommandOutput queue = run_command({"squeue", "-h", "-r", "-j", job_, "-o", "%K %T"});
      if (queue.exit_code != 0) {
        // A busy controller times out now and then; a minute of failures is not that.
        if (++squeue_failures * options_.slurm.poll_every_s > 60.0) {
          throw InputError("squeue exited " + std::to_string(queue.exit_code) + ": " + first_line(queue.err) +
                           "; the job runs on: `uavbench suite ... --resume` once it has ended");
        }
      } else {
        squeue_failures = 0;
        read_queue(queue.out);
        account_for_cells();
      }
      if (book_.all_ended()) break;
      if (options_.progress_every_s > 0 && book_.seconds_since_last_line() >= options_.progress_every_s) {
        book_.heartbeat();
      }
      for (double slept = 0; slept < options_.slurm.poll_every_s && !stop_signal(); slept += 0.1) usleep(100000);
    }
  }

 private:
  void read_queue(const std::string& text) {
    queued_.clear();
    running_ = 0;
    std::stringstream in(text);
    std::string task, state;
    while (in >> task >> state) {
      if (task.find_first_not_of("0123456789") != std::string::npos) continue;
      queued_.insert(std::stoi(task));
      if (state == "RUNNING" || state == "COMPLETING") ++running_;
    }
    say_where();
  }

  // The progress line's part: the queue as squeue last told it.
  void say_where() {
    book_.set_where(std::to_string(running_) + " running and " +
                        std::to_string(queued_.size() - std::min<std::size_t>(running_, queued_.size())) +
                        " queued in Slurm job " + job_,
                    std::max(1, running_));
  }

  // Every cell that has a result, or whose task has left the queue.
  void account_for_cells() {
    std::map<int, std::string> states;
    bool states_read = false;
    for (std::size_t i = 0; i < book_.cells().size(); ++i) {
      const int task = static_cast<int>(i);
      if (book_.ended(i)) continue;
      if (is_complete(spec_, *book_.cells()[i], out_)) {
        book_.finished(i);
        continue;
      }
      if (queued_.count(task)) continue;
      if (!states_read) {
        states = ended_task_states(job_);
        states_read = true;
      }
      book_.failed(i, failure_reason(*book_.cells()[i], task, states));
    }
  }

  // A failed step keeps its own reason (failed.json, status "failed");
  // otherwise Slurm's account of the task is the reason, recorded in
  // failed.json so that the report lists it.
  std::string failure_reason(const SuiteCell& cell, int task, const std::map<int, std::string>& states) {
    const fs::path failed = kCellFailedFile.in_cell(out_ / cell.dir);
    CellRecord record;
    try {
      if (fs::exists(failed)) record = json::parse(read_file(failed.string())).get<CellRecord>();
    } catch (const std::exception&) {
    }
    if (record.status == "failed" && record.reason) return *record.reason;
    const std::string id = job_ + "_" + std::to_string(task);
    const auto state = states.find(task);
    std::string reason = "Slurm task " + id + " ended " +
                         (state != states.end() ? state->second : "(Slurm no longer knows how)") +
                         " without a result; log slurm/logs/" + id + ".log";
    if (is_learner(cell) && fs::exists(kTrainStateFile.in_cell(out_ / cell.dir))) {
      reason += "; --resume continues its checkpoint";
    }
    CellRecord written = cell_record(spec_, cell, "failed");
    written.ran_on = record.ran_on;  // an interrupted task said where it ran
    written.reason = reason;
    fs::create_directories(out_ / cell.dir);  // a task cancelled before it started made none
    write_file_atomically(failed.string(), cell_file_text(written));
    return reason;
  }

  // Ctrl-C (or SIGTERM) while waiting: the array is Slurm's, not ours.
  void stop_waiting() {
    summary_.detached = true;
    if (stop_signal() == SIGINT && isatty(STDIN_FILENO)) {
      std::cerr << "\nsuite " << spec_.name << ": cancel Slurm job " << job_
                << " (its running cells checkpoint and stop)? [y/N] " << std::flush;
      clear_stop_signal();
      std::string answer;
      std::getline(std::cin, answer);
      if (!answer.empty() && (answer[0] == 'y' || answer[0] == 'Y')) {
        const CommandOutput r = run_command({"scancel", job_});
        std::cerr << (r.exit_code == 0 ? "cancelled Slurm job " + job_ : "scancel failed: " + first_line(r.err))
                  << std::endl;
        summary_.detached = false;
      }
    }
    summary_.interrupted = true;
  }

  const SuiteSpec& spec_;
  const SuiteRunOptions& options_;
  const fs::path out_;
  const std::string job_;
  CellBookkeeping& book_;
  SuiteRunSummary& summary_;
  std::set<int> queued_;  // task ids squeue lists
  int running_ = 0;
};

}  // namespace

int default_task_minutes(const SuiteSpec& spec, const std::vector<const SuiteCell*>& cells) {
  // A MuJoCo learner at a slow 20 ms per environment step (each with one
  // gradient step): about a third of SAC's pace with the SB3 zoo's networks
  // on one loaded core here (docs/suites.md, "On a cluster").
  constexpr double kMujocoSecondsPerStep = 0.020;
  double longest_s = 0.0;
  for (const SuiteCell* cell : cells) {
    const SuiteMethod& m = *cell->method;
    double budget_s = 0.0;
    const LearnerBudget budget = learner_budget(m, cell->scene);
    if (budget.steps > 0) {
      budget_s = static_cast<double>(budget.steps) * kMujocoSecondsPerStep;
    } else if (m.kind == SuiteMethod::Kind::kLearner) {
      const int max_steps = load_scene(resolve_suite_scene(spec, cell->scene)).max_steps();
      budget_s = static_cast<double>(budget.episodes) * max_steps / 25.0;
    } else {
      budget_s = 3.0 * m.time_limit_s;
    }
    longest_s = std::max(longest_s, budget_s);
  }
  return static_cast<int>(std::ceil(longest_s / 60.0)) + 10;
}

std::string slurm_batch_script(const std::string& program, const std::string& suite_file, const std::string& out,
                               const std::vector<const SuiteCell*>& cells) {
  std::ostringstream script;
  script << "#!/bin/bash\n"
         << "# Written by `uavbench suite --backend slurm`: array task i runs cells[i]\n"
         << "# through `uavbench suite-cell`, the code the local backend's workers run.\n"
         << "cells=(\n";
  for (const SuiteCell* cell : cells) script << "  " << shell_quoted(cell->dir) << "\n";
  script << ")\n"
         << "exec " << shell_quoted(program) << " suite-cell " << shell_quoted(suite_file) << " --out "
         << shell_quoted(out) << " --cell \"${cells[$SLURM_ARRAY_TASK_ID]}\"\n";
  return script.str();
}

void check_no_live_slurm_jobs(const fs::path& out, const std::string& out_as_given) {
  const json jobs = read_jobs(out);
  for (const json& submission : jobs["submissions"]) {
    const std::string job = submission.value("job_id", "");
    if (job.empty()) continue;
    const CommandOutput queue = run_command({"squeue", "-h", "-r", "-j", job, "-o", "%K"});
    if (queue.exit_code == 127 && queue.err.empty()) return;  // no Slurm here: nothing can be queued
    const auto tasks = std::count(queue.out.begin(), queue.out.end(), '\n');
    if (queue.exit_code == 0 && tasks > 0) {
      throw InputError(out_as_given + ": Slurm job " + job + " of this suite still has " + std::to_string(tasks) +
                       " task(s) queued or running; wait for it (squeue -j " + job + ") or scancel it, then --resume");
    }
  }
}

namespace {

// The Slurm backend: the cells as one job array, watched until each has ended.
class SlurmBackend : public SuiteBackend {
 public:
  std::string how(const SuiteRunOptions&) const override { return "as a Slurm job array"; }
  void run(const SuiteSpec& spec, const SuiteRunOptions& options, const fs::path& out, CellBookkeeping& book,
           SuiteRunSummary& summary) override;
};

void SlurmBackend::run(const SuiteSpec& spec, const SuiteRunOptions& options, const fs::path& out, CellBookkeeping& book,
                       SuiteRunSummary& run_summary) {
  const std::vector<const SuiteCell*>& pending = book.cells();
  SuiteRunSummary* summary = &run_summary;
  if (pending.empty()) return;
  const SlurmOptions& slurm_options = options.slurm;
  int minutes = default_task_minutes(spec, pending);
  std::string time = std::to_string(minutes);
  if (!slurm_options.time.empty()) {
    const auto given = slurm_time_minutes(slurm_options.time);
    if (!given) throw InputError("--time: '" + slurm_options.time + "' is not a Slurm time");  // the CLI checked
    minutes = *given;
    time = slurm_options.time;
  }

  json jobs = read_jobs(out);
  const std::size_t number = jobs["submissions"].size() + 1;
  const fs::path slurm_dir = out / "slurm";
  fs::create_directories(slurm_dir / "logs");
  const fs::path script = slurm_dir / ("submit-" + std::to_string(number) + ".sh");
  const std::string suite_file = fs::absolute(spec.origin).string();
  write_file_atomically(script.string(), slurm_batch_script(options.program, suite_file, out.string(), pending));

  std::vector<std::string> argv = {"sbatch", "--parsable", "--job-name=uavbench-" + spec.name,
                                   "--array=0-" + std::to_string(pending.size() - 1) +
                                       (slurm_options.array_max > 0 ? "%" + std::to_string(slurm_options.array_max) : ""),
                                   "--output=" + (slurm_dir / "logs" / "%A_%a.log").string(),
                                   "--chdir=" + out.string(), "--time=" + time,
                                   "--cpus-per-task=" + std::to_string(slurm_options.cpus_per_task)};
  if (!slurm_options.partition.empty()) argv.push_back("--partition=" + slurm_options.partition);
  if (!slurm_options.mem.empty()) argv.push_back("--mem=" + slurm_options.mem);
  // SIGTERM to the task (which passes it to its step) a minute before the
  // limit, so that a trainer checkpoints; Slurm's own SIGTERM at the limit
  // does the same for shorter tasks.
  if (minutes >= 5) argv.push_back("--signal=B:TERM@60");
  for (const std::string& arg : slurm_options.sbatch_args) argv.push_back(arg);
  argv.push_back(script.string());
  const std::string answer = first_line(slurm(argv));
  const std::string job = answer.substr(0, answer.find(';'));  // "JOBID[;CLUSTER]"
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("sbatch: answered '" + answer + "', not a job id");
  }
  summary->slurm_job_id = job;

  json cells = json::array();
  for (const SuiteCell* cell : pending) cells.push_back(cell->dir);
  jobs["submissions"].push_back(
      {{"job_id", job}, {"submitted_at", utc_now()}, {"script", script.string()}, {"sbatch", argv}, {"cells", cells}});
  write_file_atomically((slurm_dir / "jobs.json").string(), jobs.dump(2) + "\n");
  if (!options.quiet) {
    std::cerr << "suite " << spec.name << ": submitted Slurm job " << job << ", " << pending.size()
              << " array task(s) of " << time << (time.find_first_not_of("0123456789") == std::string::npos ? " min" : "") << " each"
              << std::endl;
  }
  if (slurm_options.detach) {
    summary->detached = true;
    return;
  }
  SlurmWatch(spec, options, out, job, book, *summary).run();
}

}  // namespace

std::unique_ptr<SuiteBackend> make_slurm_backend() { return std::make_unique<SlurmBackend>(); }

}  // namespace uavbench
