#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/planners/planner.hpp"

namespace uavbench {

// Planners x seeds on one scene, in OMPL's benchmark convention
// (ompl::tools::Benchmark): one log that OMPL's ompl_benchmark_statistics.py
// turns into a database for Planner Arena. Each run is also scored by replay
// (return, success, collisions, min clearance): those are extra properties.
struct PlanBenchConfig {
  Scene scene;
  std::vector<std::string> planners;  // registry names
  int runs = 10;                      // seeds seed, seed + 1, ..., seed + runs - 1
  double time_limit_s = 10.0;
  std::uint64_t seed = 0;
  // "key=value" for every planner that declares key; "planner:key=value"
  // for one planner.
  std::vector<std::string> settings;
};

struct PlanBenchRun {
  std::string planner;
  std::uint64_t seed = 0;
  PlanResult result;
  Flight flight;               // replay of result.path (empty path: zero-torque flight, not counted)
  double mean_clearance = 0.0; // OMPL's "solution clearance": mean over the path's states
};

struct PlanBenchResult {
  std::vector<PlanBenchRun> runs;  // planner-major order
  std::vector<std::vector<std::pair<std::string, std::string>>> planner_settings;  // per planner
  std::string start_time;          // "YYYY-MM-DD HH:MM:SS" (UTC)
  double total_time_s = 0.0;
};

// A planner with `settings` applied; InputError when a "key=value" matches
// no planner of the list or a value is refused.
std::unique_ptr<Planner> make_configured_planner(const std::string& name, const std::vector<std::string>& settings);

PlanBenchResult run_plan_bench(const PlanBenchConfig& config,
                               const std::function<void(const PlanBenchRun&)>& on_run = {});

// The log in OMPL 1.5's Benchmark::saveResultsToStream layout. "solution
// length" is the flown duration [s] (control convention), "solution
// clearance" the mean FCL clearance; "min clearance", "return", "success"
// and "collided" come from replay.
std::string ompl_benchmark_log(const PlanBenchConfig& config, const PlanBenchResult& result);

// One row per run: planner, seed, status, times, replayed scores, deviations.
std::string plan_bench_csv(const PlanBenchResult& result);

}  // namespace uavbench
