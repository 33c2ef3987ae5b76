// Collision and clearance queries per second on FCL's broadphase.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "bench_scenes.hpp"
#include "uavbench/env/collision_world.hpp"

namespace uavbench {
namespace {

template <typename Query>
void run_queries(benchmark::State& state, Query query) {
  // The argument is the obstacle count: env2's nine, or a square grid.
  const int count = static_cast<int>(state.range(0));
  const Scene scene = count == 9 ? load_scene("env2") : bench::grid_scene(static_cast<int>(std::lround(std::sqrt(count))));
  const CollisionWorld world(scene);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(0.0, 20.0);
  std::vector<std::pair<double, double>> points(1024);
  for (auto& p : points) p = {xy(rng), xy(rng)};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [x, y] = points[i++ & 1023];
    benchmark::DoNotOptimize(query(world, x, y));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["obstacles"] = static_cast<double>(world.obstacle_count());
}

void BM_Collides(benchmark::State& state) {
  run_queries(state, [](const CollisionWorld& w, double x, double y) { return w.collides(x, y, 5.0); });
}
void BM_Clearance(benchmark::State& state) {
  run_queries(state, [](const CollisionWorld& w, double x, double y) { return w.clearance(x, y, 5.0); });
}

BENCHMARK(BM_Collides)->Arg(9)->Arg(100)->Arg(400)->ArgName("obstacles");
BENCHMARK(BM_Clearance)->Arg(9)->Arg(100)->Arg(400)->ArgName("obstacles");

}  // namespace
}  // namespace uavbench
