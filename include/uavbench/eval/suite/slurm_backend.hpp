#pragma once

// The Slurm backend of `uavbench suite` (docs/suites.md, "On a cluster"):
// the cells still to run become one job array, one task per cell, each task
// running `uavbench suite-cell` for its cell on the shared output
// directory. Slurm is the scheduler; uavbench only submits, watches the
// cells' files and `squeue`, and reads why a task that left no result ended.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_file.hpp"
#include "uavbench/eval/suite/suite_progress.hpp"

namespace uavbench {

struct SuiteRunOptions;
struct SuiteRunSummary;

struct SlurmOptions {
  std::string partition;                 // "" = the cluster's default
  std::string time;                      // per task, Slurm's format; "" = from the cells' budgets
  int cpus_per_task = 1;
  std::string mem;                       // per task, e.g. "4G"; "" = the cluster's default
  int array_max = 0;                     // tasks at once (Slurm's %N); 0 = no limit
  std::vector<std::string> sbatch_args;  // passed to sbatch as they are (account, qos, ...)
  bool detach = false;                   // submit, print the job id, return
  double poll_every_s = 5.0;             // between looks at squeue and the cells
};

// Minutes of a time in Slurm's formats (MINUTES, MM:SS, HH:MM:SS, DAYS-HH,
// DAYS-HH:MM, DAYS-HH:MM:SS), rounded up; nullopt when it is none of them.
std::optional<int> slurm_time_minutes(const std::string& text);

// One task's time limit in minutes when --time is not given: the longest
// pending cell's budget with headroom. A learner is timed at a slow 25
// environment steps per second at the scene's episode limit (a tenth of
// what one core here does with the paper's networks), a planner at three
// times its limit, plus ten minutes for demonstrations, replay and tracking.
int default_task_minutes(const SuiteSpec& spec, const std::vector<const SuiteCell*>& cells);

// The batch script of one submission: task i runs cells[i]. `program` and
// every path are absolute, since the task runs on another host.
std::string slurm_batch_script(const std::string& program, const std::string& suite_file, const std::string& out,
                               const std::vector<const SuiteCell*>& cells);

// The backend (suite_backend.hpp, "slurm") submits the pending cells as
// one array and, unless options.slurm.detach, waits for it with a progress
// line, counting what each task left: cell.json (finished), failed.json (a
// step failed), or nothing (Slurm ended the task: failed.json is written
// with Slurm's state and reason). SIGINT while waiting asks on a terminal
// whether to scancel (default: no); either way the waiting stops and
// summary.detached tells that the job may run on.

// Refuses (InputError) to run anything in `out` while a job array that an
// earlier `--backend slurm` submitted there still has tasks queued or
// running: two runners in one cell directory would corrupt it. Without
// Slurm's commands on this machine nothing can be queued, and nothing is
// checked.
void check_no_live_slurm_jobs(const std::filesystem::path& out, const std::string& out_as_given);

}  // namespace uavbench
