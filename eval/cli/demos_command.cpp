// `uavbench demos`: a demonstration library, many training queries of a
// randomised scene each answered by a teacher and replayed
// (docs/demonstration-library.md).
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "uavbench/eval/suite/demonstration_library_build.hpp"

namespace uavbench::cli {

namespace {

struct DemosOptions {
  std::string scene;    // randomised: built-in name or YAML file
  std::string teacher;  // planner spec, or A+B
  int count = 0;
  std::uint64_t seed = 0;
  std::string out;      // the library's directory
  int jobs = 1;
  bool resume = false;
  bool retry_failed = false;
  bool quiet = false;
};

int run_demos(const DemosOptions& options) {
  eval::LibraryBuildOptions build;
  build.scene = options.scene;
  build.teacher = options.teacher;
  build.count = options.count;
  build.seed = options.seed;
  build.out = options.out;
  build.jobs = options.jobs;
  build.resume = options.resume;
  build.retry_failed = options.retry_failed;
  build.progress = options.quiet ? nullptr : &std::cerr;
  const eval::LibraryBuildSummary summary = eval::build_demonstration_library(build);
  nlohmann::json line;
  line["library"] = options.out;
  line["count"] = summary.count;
  line["entries"] = summary.entries;
  line["clean"] = summary.clean;
  line["planned_now"] = summary.planned_now;
  line["teacher_s"] = summary.teacher_s;
  line["wall_s"] = summary.wall_s;
  std::cout << line.dump() << '\n';
  return 0;
}

}  // namespace

void add_demos_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<DemosOptions>();
  CLI::App* command = app.add_subcommand(
      "demos",
      "Build a demonstration library: plan --count training queries of a randomised scene with a teacher, replay every "
      "answer, keep the clean landings (path, planning time, replay score) and record why the others failed "
      "(docs/demonstration-library.md)");
  command->add_option("--scene", options->scene, "Randomised scene: built-in name (env1-random, env2-random) or YAML file")
      ->required();
  command->add_option("--teacher", options->teacher,
                      "A planner as `--demonstrations planner:` takes it, NAME[:SECONDS][:KEY=VALUE]... (ompl-sst:5), or a "
                      "chain A+B whose second planner starts from the first's path, keeping the better clean answer "
                      "(ompl-sst:5+nlopt-slsqp:10)")
      ->required();
  command->add_option("--count", options->count, "Entries of the library (queries 0 .. count - 1)")->required();
  command->add_option("--seed", options->seed,
                      "Seed of the library: query i is drawn alone, from a seed derived from (seed, i) with its top bit "
                      "set, where `uavbench queries --seed S` draws a whole file from one generator seeded with S: a "
                      "library never repeats a held-out file drawn with a seed below 2^63, this same number included "
                      "(docs/demonstration-library.md)")
      ->check(kSeedValidator)
      ->capture_default_str();
  command->add_option("--out", options->out, "The library's directory: library.json, entries/, paths/, entries.csv")->required();
  command->add_option("--jobs", options->jobs, "Worker processes, each with planners of its own")->capture_default_str();
  command->add_flag("--resume", options->resume,
                    "Continue the library in --out (the same scene, teacher and seed): entries already there are kept, "
                    "the missing ones planned; a larger --count extends it");
  command->add_flag("--retry-failed", options->retry_failed,
                    "With --resume: plan again the entries that are not clean (a teacher stopped by the clock finds less "
                    "on a loaded machine)");
  command->add_flag("--quiet", options->quiet, "No progress lines");
  command->callback([&action, options] { action = [options] { return run_demos(*options); }; });
}

}  // namespace uavbench::cli
