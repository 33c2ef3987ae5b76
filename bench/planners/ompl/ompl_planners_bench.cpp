// Time to first solution and to convergence of every OMPL planner on env2 and
// env2b (Google Benchmark; wall-clock, so run it on an idle machine).
//
// - FirstSolution/<planner>/<scene>: one plan() per iteration (seeds 0, 1,
//   ...), anytime planners with stop_at_first_solution: the time is the
//   time to the first landing path (or the 30 s cap). Counters: success rate
//   (collision-free landings) and the mean return of the landed runs.
// - Convergence/<planner>/<scene>: anytime planners with a 10 s budget; the
//   counter time_to_best_s is when the last improvement came (convergence
//   within the budget), best_return the replayed return of the final path.
//
//   build/bench/planners/ompl/ompl_planners_bench --benchmark_filter=FirstSolution
#include <benchmark/benchmark.h>

#include <string>

#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace uavbench {
namespace {

constexpr double kFirstSolutionCap = 30.0;
constexpr double kConvergenceBudget = 10.0;

bool is_ompl(const std::string& name) { return name.rfind("ompl-", 0) == 0 || name.rfind("dubins-", 0) == 0; }

void first_solution(benchmark::State& state, const std::string& planner_name, const std::string& scene_name) {
  const Scene scene = load_scene(scene_name);
  std::uint64_t seed = 0;
  double successes = 0.0;
  double return_sum = 0.0;
  double first_sum = 0.0;
  for (auto _ : state) {
    std::unique_ptr<Planner> planner = make_planner(planner_name);
    if (planner->settings().has("stop_at_first_solution")) planner->settings().set("stop_at_first_solution", "true");
    const PlanResult result = planner->plan(scene, PlanBudget{kFirstSolutionCap}, seed++);
    state.PauseTiming();
    const Flight flight = replay(scene, result.path);
    if (flight.success && !flight.collided) {
      successes += 1.0;
      return_sum += flight.total_return;
      first_sum += result.time_to_first_solution_s;
    }
    state.ResumeTiming();
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["success_rate"] = successes / runs;
  state.counters["return_mean"] = successes > 0.0 ? return_sum / successes : 0.0;
  state.counters["first_solution_s"] = successes > 0.0 ? first_sum / successes : 0.0;
}

void convergence(benchmark::State& state, const std::string& planner_name, const std::string& scene_name) {
  const Scene scene = load_scene(scene_name);
  std::uint64_t seed = 0;
  double best_time_sum = 0.0;
  double return_sum = 0.0;
  double landed = 0.0;
  for (auto _ : state) {
    std::unique_ptr<Planner> planner = make_planner(planner_name);
    const PlanResult result = planner->plan(scene, PlanBudget{kConvergenceBudget}, seed++);
    state.PauseTiming();
    const Flight flight = replay(scene, result.path);
    const auto best = result.statistics.find("time_to_best_solution_s");
    if (flight.success && !flight.collided && best != result.statistics.end()) {
      landed += 1.0;
      best_time_sum += best->second;
      return_sum += flight.total_return;
    }
    state.ResumeTiming();
  }
  state.counters["success_rate"] = landed / static_cast<double>(state.iterations());
  state.counters["time_to_best_s"] = landed > 0.0 ? best_time_sum / landed : 0.0;
  state.counters["best_return"] = landed > 0.0 ? return_sum / landed : 0.0;
}

// Registered at start-up from the planner registry: a new OMPL planner is
// benchmarked without editing this file.
const bool registered = [] {
  for (const PlannerInfo& info : planner_registry()) {
    if (!is_ompl(info.name)) continue;
    const bool anytime = make_planner(info.name)->settings().has("stop_at_first_solution");
    for (const char* scene : {"env2", "env2b"}) {
      benchmark::RegisterBenchmark(("FirstSolution/" + info.name + "/" + scene).c_str(), first_solution, info.name,
                                   std::string(scene))
          ->Iterations(5)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
      if (anytime) {
        benchmark::RegisterBenchmark(("Convergence/" + info.name + "/" + scene).c_str(), convergence, info.name,
                                     std::string(scene))
            ->Iterations(3)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  return true;
}();

}  // namespace
}  // namespace uavbench
