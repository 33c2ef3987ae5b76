// Runs the NLopt trajectory optimisers on scenes x seeds and writes one CSV
// row per run, every figure taken from the replay of the returned path (the
// project's scoring), never from the optimiser's own objective. Used by
// scripts/nlopt-reference-results.sh for results/planning/nlopt/.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"
#include "uavbench/planners/trajectory_optimizer.hpp"

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

std::string statistic(const uavbench::PlanResult& r, const std::string& key) {
  const auto it = r.statistics.find(key);
  return it == r.statistics.end() ? "" : uavbench::format_double(it->second);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace uavbench;
  CLI::App app("NLopt reference optimum per scene: CSV of replayed results");
  std::string planners = "nlopt-slsqp,nlopt-mma,nlopt-cobyla";
  std::string scenes = "env1,env2,env2a,env2b";
  std::string seeds = "0";
  double time_limit = 10.0;
  std::string out;
  std::string warm_start;
  std::string paths_dir;
  std::vector<std::string> assignments;
  app.add_option("--planners", planners, "Comma-separated planner names");
  app.add_option("--scenes", scenes, "Comma-separated scene names or YAML files");
  app.add_option("--seeds", seeds, "Comma-separated seeds");
  app.add_option("--time-limit", time_limit, "Seconds per run");
  app.add_option("--warm-start", warm_start, "path.csv to warm-start every run from");
  app.add_option("--set", assignments, "key=value planner setting (repeatable)");
  app.add_option("--paths", paths_dir, "Also write DIR/<planner>_<scene>_<seed>.csv (path.csv format)");
  app.add_option("--out", out, "CSV file (default: standard output)");
  CLI11_PARSE(app, argc, argv);

  try {
    std::ostringstream csv;
    csv << "planner,scene,seed,time_limit_s,status,return,steps,success,collided,collision_steps,min_clearance,"
           "planning_time_s,time_to_first_solution_s,landing_step,starts,solves,evaluations,replay_difference\n";
    for (const std::string& scene_name : split(scenes)) {
      const Scene scene = load_scene(scene_name);
      for (const std::string& planner_name : split(planners)) {
        for (const std::string& seed_text : split(seeds)) {
          std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(planner_name).make();
          for (const std::string& a : assignments) planner->settings().assign(a, planner_name);
          if (!warm_start.empty()) {
            auto* optimizer = dynamic_cast<TrajectoryOptimizer*>(planner.get());
            if (optimizer == nullptr) throw InputError(planner_name + " takes no warm start");
            optimizer->set_warm_start_file(warm_start);
          }
          const PlanResult result = planner->plan(scene, PlanBudget{time_limit}, std::stoull(seed_text));
          const Flight flight = replay(scene, result.path);
          if (!paths_dir.empty()) {
            write_path_csv(result.path, paths_dir + "/" + planner_name + "_" + scene.name + "_" + seed_text + ".csv");
          }
          csv << planner_name << ',' << scene.name << ',' << seed_text << ',' << format_double(time_limit) << ','
              << to_string(result.status) << ',' << format_double(flight.total_return) << ',' << flight.steps << ','
              << flight.success << ',' << flight.collided << ',' << flight.collision_steps << ','
              << (std::isfinite(flight.min_clearance) ? format_double(flight.min_clearance) : "inf") << ','
              << format_double(result.planning_time_s) << ',' << format_double(result.time_to_first_solution_s) << ','
              << statistic(result, "landing_step") << ',' << statistic(result, "starts") << ','
              << statistic(result, "solves") << ',' << statistic(result, "evaluations") << ','
              << format_double(max_state_difference(flight.path, result.path)) << '\n';
          std::cerr << planner_name << " " << scene.name << " seed " << seed_text << ": " << to_string(result.status)
                    << " return " << flight.total_return << " steps " << flight.steps << " clearance "
                    << flight.min_clearance << " time " << result.planning_time_s << " s"
                    << (result.message.empty() ? "" : " (" + result.message + ")") << '\n';
        }
      }
    }
    if (out.empty()) {
      std::cout << csv.str();
    } else {
      write_file_atomically(out, csv.str());
    }
  } catch (const InputError& e) {
    std::cerr << "uavbench_nlopt_reference: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
