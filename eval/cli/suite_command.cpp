// `uavbench suite FILE.yaml --out DIR [--jobs N] [--resume] [--backend slurm ...]`,
// the hidden `uavbench suite-cell FILE.yaml --out DIR --cell CELL` that a
// Slurm array task runs, and
// `uavbench report DIR [--out OUT] [--scenes a,b] [--methods a,b] [--with OTHER_DIR:x,y]...`.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/cell_runner.hpp"
#include "uavbench/eval/suite/suite_backend.hpp"
#include "uavbench/eval/suite/suite_file.hpp"
#include "uavbench/eval/report/suite_report.hpp"
#include "uavbench/eval/suite/suite_runner.hpp"

namespace uavbench::cli {

namespace {

struct SuiteOptions {
  std::string file;       // suite YAML
  std::string out;        // output directory
  int jobs = 1;           // cells at once
  bool resume = false;    // keep the finished cells of an earlier run
  bool no_report = false; // skip the report at the end
  bool quiet = false;
  double progress_every_s = 60.0;
  std::string backend = "local";
  SlurmOptions slurm;
  std::vector<std::string> only;  // METHOD/SCENE/seed-K patterns
};

struct SuiteCellOptions {
  std::string file;  // suite YAML
  std::string out;   // the suite's output directory
  std::string cell;  // cells/<label>/<scene>/seed-<k>
};

struct ReportOptions {
  ReportRequest request;
  std::vector<std::string> with;  // OTHER_DIR:METHOD[,METHOD...], rows of other suites
};

int run_suite_command(const SuiteOptions& options) {
  const SuiteSpec spec = load_suite(options.file);
  SuiteRunOptions run;
  run.out = options.out;
  run.jobs = options.jobs;
  run.resume = options.resume;
  run.quiet = options.quiet;
  run.progress_every_s = options.progress_every_s;
  run.backend = options.backend;
  run.slurm = options.slurm;
  run.only = options.only;
  // Each cell's steps run this very program, so a suite never mixes builds.
  run.program = std::filesystem::read_symlink("/proc/self/exe").string();
  const SuiteRunSummary summary = run_suite(spec, run);
  for (const std::string& failure : summary.failed_cells) std::cerr << "failed cell: " << failure << "\n";
  if (summary.detached) {
    std::cout << "slurm job: " << summary.slurm_job_id << "\n";
    std::cerr << "Slurm job " << summary.slurm_job_id << " runs the cells on (squeue -j " << summary.slurm_job_id
              << "); once it has ended, `uavbench suite " << options.file << " --out " << options.out
              << " --resume` (or `uavbench report " << options.out << "`) finishes the suite\n";
    return summary.interrupted ? 130 : 0;  // stopped waiting (Ctrl-C), or --detach
  }
  if (summary.interrupted) {
    std::cerr << "suite interrupted: finished cells are kept; continue with `uavbench suite " << options.file
              << " --out " << options.out << " --resume`\n";
    return 130;
  }
  if (!options.no_report) std::cout << "report: " << write_suite_report(options.out) << "\n";
  std::cout << "cells: " << summary.cells << " (" << summary.finished << " run now, " << summary.skipped
            << " kept from before, " << summary.failed << " failed";
  if (summary.not_selected > 0) std::cout << ", " << summary.not_selected << " left for later by --only";
  std::cout << ")\n";
  return summary.failed > 0 ? 1 : 0;
}

// One cell of a suite, as an array task of the Slurm backend runs it: the
// code a local worker runs, recorded as having run in this Slurm task.
int run_suite_cell_command(const SuiteCellOptions& options) {
  const SuiteSpec spec = load_suite(options.file);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  const auto cell = std::find_if(cells.begin(), cells.end(), [&](const SuiteCell& c) { return c.dir == options.cell; });
  if (cell == cells.end()) throw InputError("--cell: '" + options.cell + "' is not a cell of " + options.file);
  const std::filesystem::path out = std::filesystem::absolute(options.out);
  if (is_complete(spec, *cell, out)) {
    std::cout << options.cell << ": finished before, nothing to do\n";
    return 0;
  }
  const StopSignals stop_signals;
  const std::filesystem::path dir = out / cell->dir;
  const bool resume_training = prepare_cell_directory(*cell, dir);
  const CellPlace place = this_place("slurm");
  std::cout << options.cell << ": " << (resume_training ? "resuming its training" : "starting") << " on " << place.host
            << std::endl;
  const std::string program = std::filesystem::read_symlink("/proc/self/exe").string();
  const int code = run_suite_cell(spec, *cell, dir, program, resume_training, place);
  if (code == 2) {
    // Slurm's SIGTERM (time limit, scancel, preemption): the suite that
    // waits replaces this reason by Slurm's own; one that detached finds it.
    CellRecord record = cell_record(spec, *cell, "interrupted");
    record.reason = "interrupted by signal " + std::to_string(stop_signal()) + " in Slurm task " +
                    place.slurm_job_id.value_or("?") + "_" + std::to_string(place.slurm_task_id.value_or(-1)) +
                    (resume_training || std::filesystem::exists(kTrainStateFile.in_cell(dir))
                         ? "; --resume continues its checkpoint"
                         : "");
    record.ran_on = place;
    write_file_atomically(kCellFailedFile.in_cell(dir).string(), cell_file_text(record));
    std::cerr << options.cell << ": " << *record.reason << std::endl;
  }
  std::cout << options.cell << ": " << (code == 0 ? "finished" : code == 1 ? "failed" : "interrupted") << std::endl;
  return code;
}

// A --with spec, OTHER_DIR:METHOD[,METHOD...], split at its last ':': suite
// labels have none (docs/suites.md), so a directory may.
ReusedCells parse_reused_cells(const std::string& spec) {
  const std::size_t colon = spec.rfind(':');
  auto malformed = [&] {
    return InputError("--with '" + spec + "': expected OTHER_DIR:METHOD[,METHOD...] (suite labels of that directory)");
  };
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) throw malformed();
  // A suite directory whose name holds a ':', given without its methods.
  if (std::filesystem::is_directory(std::filesystem::path(spec) / "cells")) throw malformed();
  ReusedCells reused{spec.substr(0, colon), {}};
  std::size_t from = colon + 1;
  while (true) {
    const std::size_t comma = std::min(spec.find(',', from), spec.size());
    if (comma == from) throw malformed();  // an empty label: "a,,b" or "a,"
    reused.methods.push_back(spec.substr(from, comma - from));
    if (comma == spec.size()) break;
    from = comma + 1;
  }
  return reused;
}

int run_report_command(const ReportOptions& options) {
  ReportRequest request = options.request;
  for (const std::string& spec : options.with) request.with.push_back(parse_reused_cells(spec));
  std::cout << write_suite_report(request) << "\n";
  return 0;
}

}  // namespace

void add_suite_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<SuiteOptions>();
  CLI::App* command = app.add_subcommand(
      "suite", "Run every cell (method x scene x seed) of a suite file: train or plan, then eval (a MuJoCo task: train "
               "only); then write the report");
  command->add_option("FILE", options->file,
                      "Suite YAML (see suites/smoke.yaml); `queries: {SCENE: FILE}` or `{SCENE: [FILE, FILE2, ...]}` "
                      "has every cell of SCENE answer each query file, the first into queries/, file K into "
                      "queries-K/ (docs/suites.md, \"Queries\")")
      ->required();
  command->add_option("--out", options->out, "Output directory: cells/<method>/<scene>/seed-<k>/, report.md")
      ->required();
  command->add_option("--jobs", options->jobs, "Cells run at once, each pinned to one math thread")
      ->check(CLI::Range(1, 64));
  command->add_flag("--resume", options->resume, "Continue an earlier run in --out; finished cells are not recomputed (a query file added to a scene's "
                    "list runs only its own steps in them)");
  command->add_option("--only", options->only,
                      "Run only the cells named by these patterns, METHOD/SCENE/seed-K with shell wildcards "
                      "(e.g. 'sacher*/env2b/*', 'sac/*/seed-[12]'; comma-separated or repeated, so a bracket set has "
                      "no commas); they run in the patterns' order, the others wait for a later --resume")
      ->delimiter(',')
      ->allow_extra_args(false);
  command->add_flag("--no-report", options->no_report, "Do not write the report at the end");
  command->add_flag("--quiet", options->quiet, "No progress lines");
  command->add_option("--progress-every", options->progress_every_s,
                      "Seconds between lines on what the running cells are at (0: only when a cell starts or ends)")
      ->check(CLI::Range(0.0, 86400.0));
  // The backends' table says what there is (eval/suite/suite_backend.hpp).
  std::string backends;
  const std::vector<SuiteBackendRegistry::Entry>& entries = SuiteBackendRegistry::instance().entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    backends += (i == 0 ? "" : i + 1 == entries.size() ? " or " : ", ") + entries[i].name + " (" + entries[i].summary + ")";
  }
  command->add_option("--backend", options->backend, "Where the cells run: " + backends)
      ->check(CLI::IsMember(SuiteBackendRegistry::instance().names()));
  const std::string slurm_group = "Slurm backend (--backend slurm; docs/suites.md, \"On a cluster\")";
  command->add_option("--partition", options->slurm.partition, "Partition of the array (default: the cluster's)")
      ->group(slurm_group);
  command->add_option("--time", options->slurm.time,
                      "Time limit per task in Slurm's format, e.g. 90 or 1:30:00 (default: the longest cell's "
                      "budget with headroom)")
      ->group(slurm_group);
  command->add_option("--cpus-per-task", options->slurm.cpus_per_task, "CPUs per task")
      ->check(CLI::Range(1, 1024))
      ->group(slurm_group);
  command->add_option("--mem", options->slurm.mem, "Memory per task, e.g. 4G (default: the cluster's)")
      ->group(slurm_group);
  command->add_option("--array-max", options->slurm.array_max, "Tasks running at once (Slurm's %N throttle)")
      ->check(CLI::Range(1, 100000))
      ->group(slurm_group);
  command->add_option("--sbatch-arg", options->slurm.sbatch_args,
                      "Passed to sbatch as it is, e.g. --sbatch-arg=--account=proj (repeatable)")
      ->allow_extra_args(false)
      ->group(slurm_group);
  command->add_flag("--detach", options->slurm.detach,
                    "Submit, print the job id and return; --resume or `uavbench report` finish later")
      ->group(slurm_group);
  command->add_option("--poll-every", options->slurm.poll_every_s, "Seconds between looks at squeue while waiting")
      ->check(CLI::Range(0.1, 3600.0))
      ->group(slurm_group);
  command->callback([&action, options, command] {
    for (const char* name : {"--partition", "--time", "--cpus-per-task", "--mem", "--array-max", "--sbatch-arg",
                             "--detach", "--poll-every"}) {
      if (options->backend != "slurm" && command->count(name) > 0) {
        throw CLI::ValidationError(name, "only with --backend slurm");
      }
    }
    if (!options->slurm.time.empty() && !slurm_time_minutes(options->slurm.time)) {
      throw CLI::ValidationError("--time", "'" + options->slurm.time +
                                               "' is not a Slurm time (MINUTES, MM:SS, HH:MM:SS, DAYS-HH, DAYS-HH:MM "
                                               "or DAYS-HH:MM:SS)");
    }
    if (options->backend == "slurm" && command->count("--jobs") > 0) {
      throw CLI::ValidationError("--jobs", "the local backend's; with --backend slurm use --array-max");
    }
    action = [options] { return run_suite_command(*options); };
  });
}

void add_suite_cell_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<SuiteCellOptions>();
  // No description: hidden from --help; the Slurm backend's batch script calls it.
  CLI::App* command = app.add_subcommand("suite-cell", "");
  command->add_option("FILE", options->file, "Suite YAML")->required();
  command->add_option("--out", options->out, "The suite's output directory")->required();
  command->add_option("--cell", options->cell, "The cell, cells/<label>/<scene>/seed-<k>")->required();
  command->callback([&action, options] { action = [options] { return run_suite_cell_command(*options); }; });
}

void add_report_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* command =
      app.add_subcommand("report", "Write DIR/report.md, DIR/tables/*.csv and DIR/figures/ from a suite's cells");
  command->add_option("DIR", options->request.dir, "A suite output directory")->required();
  command->add_option("--out", options->request.out, "Write the report here instead of DIR (a report on part of a suite)");
  command->add_option("--scenes", options->request.scenes, "Only these scenes (comma-separated)")->delimiter(',');
  command->add_option("--methods", options->request.methods, "Only these methods, by suite label (comma-separated)")
      ->delimiter(',');
  command->add_option("--with", options->with,
                      "OTHER_DIR:METHOD[,METHOD...]: rows of these methods of another suite output directory beside "
                      "this suite's, on its scenes, read where they are and not rerun (e.g. a paper baseline; "
                      "repeatable)")
      ->allow_extra_args(false);
  command->callback([&action, options] { action = [options] { return run_report_command(*options); }; });
}

}  // namespace uavbench::cli
