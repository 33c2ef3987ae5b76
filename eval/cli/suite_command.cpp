// `uavbench suite FILE.yaml --out DIR [--jobs N] [--resume]` and
// `uavbench report DIR [--out OUT] [--scenes a,b] [--methods a,b]`.
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "uavbench/core/error.hpp"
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
};

struct ReportOptions {
  ReportRequest request;
};

int run_suite_command(const SuiteOptions& options) {
  const SuiteSpec spec = load_suite(options.file);
  SuiteRunOptions run;
  run.out = options.out;
  run.jobs = options.jobs;
  run.resume = options.resume;
  run.quiet = options.quiet;
  run.progress_every_s = options.progress_every_s;
  // Each cell's steps run this very program, so a suite never mixes builds.
  run.program = std::filesystem::read_symlink("/proc/self/exe").string();
  const SuiteRunSummary summary = run_suite(spec, run);
  for (const std::string& failure : summary.failed_cells) std::cerr << "failed cell: " << failure << "\n";
  if (summary.interrupted) {
    std::cerr << "suite interrupted: finished cells are kept; continue with `uavbench suite " << options.file
              << " --out " << options.out << " --resume`\n";
    return 130;
  }
  if (!options.no_report) std::cout << "report: " << write_suite_report(options.out) << "\n";
  std::cout << "cells: " << summary.cells << " (" << summary.finished << " run now, " << summary.skipped
            << " kept from before, " << summary.failed << " failed)\n";
  return summary.failed > 0 ? 1 : 0;
}

int run_report_command(const ReportOptions& options) {
  std::cout << write_suite_report(options.request) << "\n";
  return 0;
}

}  // namespace

void add_suite_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<SuiteOptions>();
  CLI::App* command = app.add_subcommand(
      "suite", "Run every cell (method x scene x seed) of a suite file: train or plan, then eval; then write the report");
  command->add_option("FILE", options->file, "Suite YAML (see suites/smoke.yaml)")->required();
  command->add_option("--out", options->out, "Output directory: cells/<method>/<scene>/seed-<k>/, report.md")
      ->required();
  command->add_option("--jobs", options->jobs, "Cells run at once, each pinned to one math thread")
      ->check(CLI::Range(1, 64));
  command->add_flag("--resume", options->resume, "Continue an earlier run in --out; finished cells are not recomputed");
  command->add_flag("--no-report", options->no_report, "Do not write the report at the end");
  command->add_flag("--quiet", options->quiet, "No progress lines");
  command->add_option("--progress-every", options->progress_every_s,
                      "Seconds between lines on what the running cells are at (0: only when a cell starts or ends)")
      ->check(CLI::Range(0.0, 86400.0));
  command->callback([&action, options] { action = [options] { return run_suite_command(*options); }; });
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
  command->callback([&action, options] { action = [options] { return run_report_command(*options); }; });
}

}  // namespace uavbench::cli
