// `uavbench queries`: draw a held-out set of (start, goal) pairs from a
// randomised scene, so that every method is scored on the same ones
// (docs/generalisation.md).
#include <iostream>
#include <memory>

#include "command.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::cli {

namespace {

struct QueriesOptions {
  std::string scene;       // built-in name or YAML file
  int count = 200;
  std::uint64_t seed = 0;
  std::string out;         // the query file
};

int run_queries(const QueriesOptions& options) {
  const Scene scene = load_scene(options.scene);
  check_output_file(options.out, "--out");
  const std::vector<Query> queries = draw_queries(scene, options.count, options.seed);
  write_file_atomically(options.out, queries_csv(queries));
  std::cerr << "uavbench queries: " << queries.size() << " queries of scene " << scene.name << " (seed " << options.seed
            << ") in " << options.out << '\n';
  return 0;
}

}  // namespace

void add_queries_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<QueriesOptions>();
  CLI::App* command = app.add_subcommand(
      "queries",
      "Draw N (start, goal) pairs from a randomised scene's ranges into a CSV file: the held-out queries that "
      "`eval --queries` and `plan --queries` score every method on");
  command->add_option("--scene", options->scene, "Randomised scene: built-in name (env1-random, env2-random) or YAML file")
      ->required();
  command->add_option("--count", options->count, "Number of queries")->check(CLI::Range(1, 1000000))->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the draw: the same seed gives the same file")
      ->check(kSeedValidator)
      ->capture_default_str();
  command->add_option("--out", options->out, "Query file to write (CSV: query,x,y,z,psi,psi_dot,goal_x,goal_y)")->required();
  command->callback([&action, options] { action = [options] { return run_queries(*options); }; });
}

}  // namespace uavbench::cli
