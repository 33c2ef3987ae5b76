// `uavbench plan`, `uavbench planners` and `uavbench plan-bench`: run the
// registered planners on a scene and score their paths by replay.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/version.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"
#include "uavbench/eval/suite/query_difficulty.hpp"
#include "uavbench/eval/tracking/vehicle_file.hpp"
#include "uavbench/planners/plan_bench.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace uavbench::cli {

namespace {

// Exit codes beyond the CLI's 0 / 2 (bad input) / 3 (internal error).
constexpr int kExitNoSolution = 4;      // approximate or timeout: nothing lands
constexpr int kExitInvalidProblem = 5;  // the problem cannot be posed (e.g. the start collides)

struct PlanOptions {
  std::string planner;               // registry name
  std::string scene;                 // built-in name or YAML file
  double time_limit_s = 10.0;        // every planner stops by then
  std::uint64_t seed = 0;            // seeds the planner's random numbers
  std::string out;                   // directory for path.csv and run.json
  std::vector<std::string> settings; // key=value for the planner's settings
  bool verbose = false;              // settings line and OMPL's own messages on stderr
  std::string queries;               // query file: plan for each of its queries
  std::string vehicle;               // with --queries: the vehicle that tracks each path
};

void check_time_limit(double seconds) {
  if (!(seconds > 0.0 && seconds <= kMaxTimeLimitS)) {
    throw InputError("--time-limit " + format_double(seconds) + ": must be > 0 and at most " + format_double(kMaxTimeLimitS) +
                     " seconds");
  }
}

void apply_settings(Planner& planner, const std::vector<std::string>& assignments) {
  for (const std::string& assignment : assignments) planner.settings().assign(assignment, planner.name());
}

std::map<std::string, std::string> planner_settings(const Planner& planner) {
  std::map<std::string, std::string> settings;
  for (const auto& [key, value] : planner.settings().values()) settings[key] = value;
  return settings;
}

nlohmann::json settings_json(const Planner& planner) {
  const std::map<std::string, std::string> settings = planner_settings(planner);
  return settings.empty() ? nlohmann::json::object() : nlohmann::json(settings);
}

int exit_code(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExactSolution: return 0;
    case PlanStatus::kInvalidProblem: return kExitInvalidProblem;
    default: return kExitNoSolution;
  }
}

// `plan --queries FILE`: one planning run per query, in the scene fixed at
// its start and goal, each with a fresh planner and seed `seed + query`,
// scored like every other method's answers (query_scoring.hpp).
int run_plan_queries(const PlanOptions& options) {
  check_time_limit(options.time_limit_s);
  const Scene scene = load_scene(options.scene);
  const std::vector<Query> queries = read_queries_csv(options.queries);
  check_queries_for_scene(queries, scene, options.queries);
  const eval::VehicleConfig vehicle = options.vehicle.empty() ? eval::VehicleConfig{} : eval::load_vehicle_file(options.vehicle);
  const PlannerRegistry::Entry& entry = PlannerRegistry::instance().find(options.planner);
  apply_settings(*entry.make(), options.settings);  // a bad setting fails before any planning
  // Made once every query is answered: a planner reads some of its input
  // only when it plans (warm_start), and a refused run leaves nothing.
  check_output_directory(options.out, "--out");
  set_planner_diagnostics(options.verbose);
  std::cerr << "uavbench plan: planner " << options.planner << ", " << queries.size() << " queries of scene " << scene.name
            << " (" << options.queries << "), time limit " << options.time_limit_s << " s each, out " << options.out << '\n';

  const eval::QueryScorer scorer(scene, vehicle);
  const eval::QueryRun run = eval::answer_queries(
      scorer, queries,
      [&](const Query& query) {
        std::unique_ptr<Planner> planner = entry.make();
        apply_settings(*planner, options.settings);
        const PlanResult result = planner->plan(scene_for_query(scene, query), PlanBudget{options.time_limit_s},
                                                options.seed + static_cast<std::uint64_t>(query.id));
        return eval::QueryAnswer{result.path, result.planning_time_s, to_string(result.status)};
      },
      "uavbench plan", 10);
  const std::vector<bool> easy = eval::easy_queries(scene, queries);
  QueriesSummary summary = eval::summarise_queries(run.outcomes, &easy);
  summary.scene = scene.name;
  summary.query_file = options.queries;
  summary.method = "planner";
  summary.source = options.planner;
  summary.time_limit_s = options.time_limit_s;
  summary.vehicle = options.vehicle.empty() ? "default" : options.vehicle;
  create_output_directory(options.out, "--out");
  eval::write_query_results(options.out, summary, run.outcomes, run.paths);
  std::cout << nlohmann::json(summary).dump() << '\n';
  return 0;
}

int run_plan(const PlanOptions& options) {
  if (!options.queries.empty()) return run_plan_queries(options);
  check_time_limit(options.time_limit_s);
  const Scene scene = load_scene(options.scene);
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(options.planner).make();
  apply_settings(*planner, options.settings);
  // Made after planning: a planner reads some of its input only when it
  // plans (warm_start), and a refused run leaves nothing.
  check_output_directory(options.out, "--out");
  set_planner_diagnostics(options.verbose);
  if (options.verbose) {
    std::cerr << "uavbench plan: planner " << planner->name() << ", scene " << scene.name << ", time limit "
              << options.time_limit_s << " s, seed " << options.seed << ", settings " << settings_json(*planner).dump()
              << '\n';
  }

  const PlanResult result = planner->plan(scene, PlanBudget{options.time_limit_s}, options.seed);

  PlanRunRecord run;
  run.planner = planner->name();
  run.scene = scene.name;
  run.scene_source = options.scene;
  run.seed = options.seed;
  run.time_limit_s = options.time_limit_s;
  run.settings = planner_settings(*planner);
  run.status = to_string(result.status);
  run.message = result.message;
  run.planning_time_s = result.planning_time_s;
  if (result.time_to_first_solution_s >= 0.0) run.time_to_first_solution_s = result.time_to_first_solution_s;
  for (const auto& [key, value] : result.statistics) run.statistics[key] = value;
  run.uavbench_version = kVersion;

  nlohmann::json summary;
  summary["planner"] = planner->name();
  summary["scene"] = scene.name;
  summary["status"] = to_string(result.status);
  summary["planning_time_s"] = result.planning_time_s;
  if (!result.path.empty()) {
    // Re-scored by replay, never by the planner's own numbers.
    const Flight flight = replay(scene, result.path);
    ReplayScore scored;
    scored.total_return = flight.total_return;
    scored.landed = flight.success;
    scored.collided = flight.collided;
    scored.collision_steps = flight.collision_steps;
    scored.steps = flight.steps;
    scored.min_clearance = flight.min_clearance;
    scored.max_state_difference = max_state_difference(result.path, flight.path);
    run.replay = scored;
    const nlohmann::json scored_json = scored;
    summary["return"] = scored_json["return"];
    summary["landed"] = flight.success;
    summary["clean"] = flight.success && !flight.collided;
    summary["collided"] = scored_json["collided"];
    summary["min_clearance"] = scored_json["min_clearance"];
  }
  if (!result.message.empty()) summary["message"] = result.message;
  // The path and the run.json that scores it, written together.
  create_output_directory(options.out, "--out");
  FileBatch outputs;
  const std::filesystem::path out(options.out);
  if (!result.path.empty()) outputs.add(kPlanPathFile.in_out(out).string(), path_csv(result.path));
  outputs.add(kPlanRunFile.in_out(out).string(), cell_file_text(run));
  outputs.commit();
  if (result.path.empty()) std::filesystem::remove(kPlanPathFile.in_out(out));
  std::cout << summary.dump() << '\n';
  return exit_code(result.status);
}

struct PlannersOptions {
  bool settings = false;  // also list every planner's settings
};

int run_planners(const PlannersOptions& options) {
  for (const PlannerRegistry::Entry& info : PlannerRegistry::instance().entries()) {
    std::cout << info.name << "  " << info.summary << '\n';
    if (!options.settings) continue;
    const std::unique_ptr<Planner> planner = info.make();
    for (const auto& [key, entry] : planner->settings().entries()) {
      std::cout << "    " << key << " = " << entry.get() << "  " << entry.range << "  " << entry.help << '\n';
    }
  }
  return 0;
}

struct PlanBenchOptions {
  std::string scene;
  std::string planners;               // comma-separated registry names
  int runs = 10;                      // seeds seed, seed + 1, ...
  double time_limit_s = 10.0;
  std::uint64_t seed = 0;
  std::string out;                    // OMPL benchmark log
  std::string csv;                    // optional: one row per run
  std::vector<std::string> settings;  // key=value, or planner:key=value for one planner
};

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

int run_plan_bench(const PlanBenchOptions& options) {
  check_time_limit(options.time_limit_s);
  // The log comes after every run: a bad path must fail before them.
  check_output_file(options.out, "--out");
  if (!options.csv.empty()) check_output_file(options.csv, "--csv");
  if (options.runs < 1) throw InputError("--runs must be >= 1");
  PlanBenchConfig config;
  config.scene = load_scene(options.scene);
  config.planners = split_commas(options.planners);
  if (config.planners.empty()) throw InputError("--planners: give at least one planner name");
  if (config.planners.size() == 1 && config.planners[0] == "all") {
    config.planners.clear();
    config.planners = PlannerRegistry::instance().names();
  }
  config.runs = options.runs;
  config.time_limit_s = options.time_limit_s;
  config.seed = options.seed;
  config.settings = options.settings;
  // Fail on a bad name or setting before spending any time planning.
  for (const std::string& name : config.planners) make_configured_planner(name, config.settings);
  std::cerr << "uavbench plan-bench: scene " << config.scene.name << ", planners " << options.planners << ", "
            << config.runs << " runs from seed " << config.seed << ", time limit " << config.time_limit_s << " s\n";

  const PlanBenchResult result = run_plan_bench(config, [](const PlanBenchRun& run) {
    std::cerr << "  " << run.planner << " seed " << run.seed << ": " << to_string(run.result.status) << ", return "
              << run.flight.total_return << ", " << run.result.planning_time_s << " s\n";
  });
  write_file_atomically(options.out, ompl_benchmark_log(config, result));
  if (!options.csv.empty()) write_file_atomically(options.csv, plan_bench_csv(result));
  nlohmann::json summary;
  summary["log"] = options.out;
  summary["runs"] = result.runs.size();
  summary["total_time_s"] = result.total_time_s;
  std::cout << summary.dump() << '\n';
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* command = app.add_subcommand(
      "plan", "Run one planner on a scene; write path.csv and run.json to --out. Exit 0 when the path lands without a collision, " +
                  std::to_string(kExitNoSolution) + " when no such path was found, " +
                  std::to_string(kExitInvalidProblem) + " when the problem is invalid");
  command->add_option("--planner", options->planner, "Planner name (see `uavbench planners`)")->required();
  command->add_option("--scene", options->scene, "Built-in scene name or scene YAML file")->required();
  command->add_option("--time-limit", options->time_limit_s, "Planning time limit [s]; every planner stops by then")
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the planner's random numbers")->check(kSeedValidator)->capture_default_str();
  command->add_option("--out", options->out, "Output directory (path.csv, run.json)")->required();
  command->add_option("--set", options->settings,
                      "key=value for a planner setting (repeatable; `uavbench planners --settings` lists them)");
  command->add_flag("--verbose", options->verbose,
                    "Say on stderr what is planned (planner, settings) and let OMPL print its own warnings; "
                    "run.json records the settings either way");
  auto* queries = command->add_option(
      "--queries", options->queries,
      "A query file (`uavbench queries`) of --scene: plan for each query (seed + query), score and track each path, "
      "write queries.csv, paths.csv and queries.json to --out; exit 0 once every query is answered or given up "
      "(docs/generalisation.md)");
  command->add_option("--vehicle", options->vehicle, "With --queries: vehicle YAML of the tracking (default: parameter set A)")
      ->needs(queries);
  command->callback([&action, options] { action = [options] { return run_plan(*options); }; });
}

void add_planners_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<PlannersOptions>();
  CLI::App* command = app.add_subcommand("planners", "List the registered planners");
  command->add_flag("--settings", options->settings, "Also list each planner's settings: value, range, meaning");
  command->callback([&action, options] { action = [options] { return run_planners(*options); }; });
}

void add_plan_bench_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<PlanBenchOptions>();
  CLI::App* command = app.add_subcommand(
      "plan-bench",
      "Run planners for several seeds on a scene; write an OMPL benchmark log (ompl_benchmark_statistics.py, "
      "Planner Arena) with the replayed return, success and min clearance as extra properties");
  command->add_option("--scene", options->scene, "Built-in scene name or scene YAML file")->required();
  command->add_option("--planners", options->planners, "Comma-separated planner names, or 'all'")->required();
  command->add_option("--runs", options->runs, "Runs per planner (seeds seed, seed+1, ...)")->capture_default_str();
  command->add_option("--time-limit", options->time_limit_s, "Time limit per run [s]")->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the first run")->check(kSeedValidator)->capture_default_str();
  command->add_option("--out", options->out, "Benchmark log file (OMPL format)")->required();
  command->add_option("--csv", options->csv, "Also write one CSV row per run to this file");
  command->add_option("--set", options->settings,
                      "key=value for every planner that has the setting, or planner:key=value for one (repeatable)");
  command->callback([&action, options] { action = [options] { return run_plan_bench(*options); }; });
}

}  // namespace uavbench::cli
