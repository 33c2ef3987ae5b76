// Environment steps per second: the learners' inner loop.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_scenes.hpp"
#include "uavbench/env/uav_environment.hpp"

namespace uavbench {
namespace {

void run_steps(benchmark::State& state, const Scene& scene) {
  UavEnvironment env(scene);
  env.reset(0);
  double tau_phase = 0.0;
  for (auto _ : state) {
    // A gentle weave so that the path crosses the obstacle field.
    const StepResult r = env.step(0.3 * std::sin(tau_phase += 0.05));
    benchmark::DoNotOptimize(r);
    if (r.done) env.reset(0);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["obstacles"] = static_cast<double>(scene.obstacles.size());
}

void BM_EnvironmentStep_NoObstacles(benchmark::State& state) { run_steps(state, load_scene("env1")); }
void BM_EnvironmentStep_Env2NineObstacles(benchmark::State& state) { run_steps(state, load_scene("env2")); }
void BM_EnvironmentStep_400Obstacles(benchmark::State& state) { run_steps(state, bench::grid_scene(20)); }

BENCHMARK(BM_EnvironmentStep_NoObstacles);
BENCHMARK(BM_EnvironmentStep_Env2NineObstacles);
BENCHMARK(BM_EnvironmentStep_400Obstacles);

}  // namespace
}  // namespace uavbench
