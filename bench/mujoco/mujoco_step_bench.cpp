// Control steps per second of each locomotion task (frame_skip physics
// steps each): what a learner's environment loop costs on them.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "uavbench/mujoco/locomotion_task.hpp"
#include "uavbench/mujoco/mujoco_environment.hpp"
#include "uavbench/mujoco/portable_random.hpp"

namespace uavbench::mujoco {
namespace {

// Random actions in [-1, 1], a new episode whenever one ends, as in
// training's warm-up.
void BM_ControlStep(benchmark::State& state, const std::string& task) {
  MujocoEnvironment env(find_locomotion_task(task));
  std::vector<double> observation(env.observation_size());
  std::vector<double> action(env.action_size());
  std::mt19937_64 random(1);
  std::uint64_t seed = 0;
  env.reset(seed, observation.data());
  std::int64_t episodes = 1;
  for (auto _ : state) {
    for (double& a : action) a = uniform_draw(random, -1.0, 1.0);
    const LocomotionStep step = env.step(action.data(), observation.data());
    benchmark::DoNotOptimize(observation.data());
    if (step.terminated || step.truncated) {
      env.reset(++seed, observation.data());
      ++episodes;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["frame_skip"] = env.task().frame_skip();
  state.counters["steps_per_episode"] = static_cast<double>(state.iterations()) / static_cast<double>(episodes);
}

BENCHMARK_CAPTURE(BM_ControlStep, hopper, std::string("hopper"));
BENCHMARK_CAPTURE(BM_ControlStep, walker2d, std::string("walker2d"));
BENCHMARK_CAPTURE(BM_ControlStep, halfcheetah, std::string("halfcheetah"));
BENCHMARK_CAPTURE(BM_ControlStep, ant, std::string("ant"));

}  // namespace
}  // namespace uavbench::mujoco
