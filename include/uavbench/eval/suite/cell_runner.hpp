#pragma once

// One suite cell, run the same way by every backend (docs/suites.md): the
// local process pool forks a worker that calls run_suite_cell(); a Slurm
// array task runs `uavbench suite-cell`, which calls it too. So a cell's
// files do not depend on where it ran, except its timings and `ran_on`.

#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {

// What a cell's result depends on besides scene and seed: a cell made with
// other settings is not this suite's cell. A learner's budget is the one of
// `scene`'s kind: episodes on a UAV scene, steps on a MuJoCo task.
CellConfig method_config(const SuiteMethod& method, const std::string& scene);

// A digest of every file a cell reads besides the program: the scene as
// loaded (a built-in one too: a new build may change it), the vehicle file
// and demonstration files; for a MuJoCo task, its name and model.
std::string inputs_digest(const SuiteSpec& spec, const SuiteCell& cell);

// The configuration an existing cell directory was made with: config.json
// (written when the cell starts), else read back from the command line in
// an older cell.json; nullopt when it cannot be known.
std::optional<CellConfig> recorded_config(const std::filesystem::path& dir);

bool is_learner(const SuiteCell& cell);

// A finished cell's steps of its scene's further query files (queries-K,
// K > 1; docs/suites.md, "Queries") against the suite's: those still to
// run (the file was added since, or its answer is gone) and those
// answered from other contents than the file's now (edited or reordered;
// a resume refuses them). Both empty for a cell without cell.json.
struct FurtherQuerySteps {
  std::vector<std::string> to_run, changed;
};
FurtherQuerySteps further_query_steps(const SuiteSpec& spec, const SuiteCell& cell, const std::filesystem::path& dir);

// A cell's record with who it is filled in (method, kind, name, scene and
// its reference, seed, indices) and `status`; cell.json and failed.json
// start from it, whichever backend writes them.
CellRecord cell_record(const SuiteSpec& spec, const SuiteCell& cell, const std::string& status);
bool is_finished(const std::filesystem::path& out, const SuiteCell& cell);
// Finished, with every query file of its scene answered: nothing to run.
bool is_complete(const SuiteSpec& spec, const SuiteCell& cell, const std::filesystem::path& out);

// Makes the cell's directory ready to run: an unfinished earlier attempt
// starts over, except a training run that left a checkpoint, which
// continues where it stopped, and a finished cell, which is kept. Returns whether training resumes.
bool prepare_cell_directory(const SuiteCell& cell, const std::filesystem::path& dir);

// The place this process runs in: `backend` and the host; for "slurm" the
// array job and task ids from Slurm's environment.
CellPlace this_place(const std::string& backend);

// Runs the cell's steps (train or plan, then eval; a MuJoCo task's only train) in `dir` with `program`,
// each a subprocess, and writes cell.json last (failed.json when a step
// failed); in a finished cell, only the steps further_query_steps() says
// are to run. Returns 0 finished, 1 failed, 2 interrupted by SIGINT or SIGTERM
// (the step got the signal too, so that a trainer checkpointed).
int run_suite_cell(const SuiteSpec& spec, const SuiteCell& cell, const std::filesystem::path& dir,
                   const std::string& program, bool resume_training, const CellPlace& place);

// Processes started by the suite die with their parent (PR_SET_PDEATHSIG:
// SIGTERM, so that a trainer checkpoints). `parent` is the pid before fork.
void die_with_parent(int parent);

// SIGINT and SIGTERM only set a flag (stop_signal()) while one of these
// lives; the handlers before are put back after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

// The signal that asked to stop (0: none yet).
int stop_signal();
void clear_stop_signal();

}  // namespace uavbench
