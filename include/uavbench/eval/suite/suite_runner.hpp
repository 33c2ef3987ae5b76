#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/suite/slurm_backend.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {

struct SuiteRunOptions {
  std::string out;       // the suite's output directory
  int jobs = 1;          // cells run at once, each in its own processes
  bool resume = false;   // keep finished cells of an earlier run of `out`
  std::string program;   // the uavbench executable that runs each step
  bool quiet = false;    // no progress lines
  double progress_every_s = 60.0;  // between "running ..." lines; 0 = only when a cell starts or ends
  std::string backend = "local";   // a name in SuiteBackendRegistry (suite_backend.hpp): local, slurm
  SlurmOptions slurm;              // the "slurm" backend's
  // Only the cells whose name (cell_name: METHOD/SCENE/seed-K) matches one
  // of these shell patterns (fnmatch, '*' within one part); empty: every cell.
  std::vector<std::string> only;
};

struct SuiteRunSummary {
  int cells = 0;
  int skipped = 0;    // finished in an earlier run (--resume)
  int finished = 0;   // finished now
  int failed = 0;
  int not_selected = 0;  // unfinished, left out by `only`
  bool interrupted = false;
  std::vector<std::string> failed_cells;  // "dir: reason"
  std::string slurm_job_id;  // the array submitted now, if any
  bool detached = false;     // the array runs on without this process (--detach, or it stopped waiting)
};

// Runs every unfinished cell: train (or plan), then eval (a learner on a
// MuJoCo task only trains), each step a `uavbench` subprocess writing into the cell's directory, up to `jobs`
// cells at a time (or as one Slurm job array: the backends, suite_backend.hpp). A cell is finished when its `cell.json` exists (written
// atomically last), so an interrupted suite loses no finished cell and a
// failed cell is reported without stopping the others.
// A pattern of `only` that matches no cell of the suite is an InputError.
SuiteRunSummary run_suite(const SuiteSpec& spec, const SuiteRunOptions& options);

}  // namespace uavbench
