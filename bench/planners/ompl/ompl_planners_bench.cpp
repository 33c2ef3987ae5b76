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

#include <functional>
#include <optional>
#include <string>

#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace uavbench {
namespace {

constexpr double kFirstSolutionCap = 30.0;
constexpr double kConvergenceBudget = 10.0;

bool is_ompl(const std::string& name) { return name.rfind("ompl-", 0) == 0 || name.rfind("dubins-", 0) == 0; }

// Plans once per iteration (seeds 0, 1, ...) and replays each path outside
// the timed region. Of the runs whose path lands without collision (and for
// which `time_of` knows a time), it averages the replayed return and that time.
struct Landings {
  double landed = 0.0, return_sum = 0.0, time_sum = 0.0;
  double mean_return() const { return landed > 0.0 ? return_sum / landed : 0.0; }
  double mean_time() const { return landed > 0.0 ? time_sum / landed : 0.0; }
};

Landings plan_and_replay(benchmark::State& state, const std::string& planner_name, const std::string& scene_name,
                         double budget_s, bool stop_at_first_solution,
                         const std::function<std::optional<double>(const PlanResult&)>& time_of) {
  const Scene scene = load_scene(scene_name);
  std::uint64_t seed = 0;
  Landings landings;
  for (auto _ : state) {
    std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(planner_name).make();
    if (stop_at_first_solution && planner->settings().has("stop_at_first_solution")) {
      planner->settings().set("stop_at_first_solution", "true");
    }
    const PlanResult result = planner->plan(scene, PlanBudget{budget_s}, seed++);
    state.PauseTiming();
    const Flight flight = replay(scene, result.path);
    const std::optional<double> time = time_of(result);
    if (flight.success && !flight.collided && time) {
      landings.landed += 1.0;
      landings.return_sum += flight.total_return;
      landings.time_sum += *time;
    }
    state.ResumeTiming();
  }
  state.counters["success_rate"] = landings.landed / static_cast<double>(state.iterations());
  return landings;
}

void first_solution(benchmark::State& state, const std::string& planner_name, const std::string& scene_name) {
  const Landings landings = plan_and_replay(state, planner_name, scene_name, kFirstSolutionCap, true,
                                            [](const PlanResult& r) { return std::optional(r.time_to_first_solution_s); });
  state.counters["return_mean"] = landings.mean_return();
  state.counters["first_solution_s"] = landings.mean_time();
}

void convergence(benchmark::State& state, const std::string& planner_name, const std::string& scene_name) {
  const Landings landings =
      plan_and_replay(state, planner_name, scene_name, kConvergenceBudget, false, [](const PlanResult& r) {
        const auto best = r.statistics.find("time_to_best_solution_s");
        return best == r.statistics.end() ? std::nullopt : std::optional(best->second);
      });
  state.counters["time_to_best_s"] = landings.mean_time();
  state.counters["best_return"] = landings.mean_return();
}

// Registered at start-up from the planner registry: a new OMPL planner is
// benchmarked without editing this file.
const bool registered = [] {
  for (const PlannerRegistry::Entry& info : PlannerRegistry::instance().entries()) {
    if (!is_ompl(info.name)) continue;
    const bool anytime = PlannerRegistry::instance().find(info.name).make()->settings().has("stop_at_first_solution");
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
