// Training steps per second end to end: rl::train (the one run,
// rl/training/training_run.hpp) on each MuJoCo task, with and without a velocity
// goal, and on the UAV scene env1 for comparison; agent sac with its
// defaults, and the loops' defaults but for a warm-up of 300 steps. Each run
// is that warm-up (uniformly random actions, no updates) followed by about
// 1000 steps with one gradient update each, in a fresh output directory.
//
// items/s = steps with an update per CPU second of the whole train() call:
// its setup, warm-up and final checkpoint are in the time, not in the items
// (about 1 % of the time). The counters say where the wall time goes
// (update_share: drawing minibatches and update(); env_share: MuJoCo's
// steps). One run per repetition: run with --benchmark_repetitions=5 and
// read the medians.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {
namespace {

constexpr int kWarmupSteps = 300;
constexpr int kUpdateSteps = 1000;
// An env1 episode lasts until the constant descent reaches the ground, 200
// steps (Scene::max_steps): 7 of them are the warm-up and 1100 steps more.
constexpr int kUavEpisodes = 7;

// A directory of its own for each run, removed afterwards.
std::string fresh_output_directory() {
  static int runs = 0;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("uavbench-training-bench-" + std::to_string(::getpid()) + "-" +
                                     std::to_string(++runs));
  std::filesystem::remove_all(dir);
  return dir.string();
}

// scene: a built-in UAV scene, or mujoco:TASK[-velocity]; the UAV loop
// counts episodes, the MuJoCo loop environment steps (finishing the episode
// in flight, so a run may go past its budget: HalfCheetah's episodes are
// 1000 steps long).
void training_steps(benchmark::State& state, const std::string& agent, const std::string& scene) {
  TrainRequest request;
  request.agent = agent;
  request.scene = scene;
  request.seed = 1;
  request.quiet = true;
  request.settings = {{"warmup_steps", std::to_string(kWarmupSteps)}};
  if (scene.rfind("mujoco:", 0) == 0) {
    request.steps = kWarmupSteps + kUpdateSteps;
  } else {
    request.episodes = kUavEpisodes;
  }
  std::uint64_t updates = 0, env_steps = 0, episodes = 0;
  double wall_s = 0.0, update_s = 0.0, env_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    request.out_dir = fresh_output_directory();
    state.ResumeTiming();
    const TrainResult result = train(request);
    state.PauseTiming();
    if (result.status != TrainStatus::kComplete) {
      state.SkipWithError(("training did not complete: " + result.message).c_str());
      break;
    }
    const TrainRunRecord run =
        nlohmann::json::parse(read_file(kTrainRunFile.in_out(request.out_dir).string()))
            .get<TrainRunRecord>();
    updates += run.timings.updates;
    env_steps += run.timings.env_steps;
    episodes += static_cast<std::uint64_t>(run.episodes_done);
    wall_s += run.timings.wall_s;
    update_s += run.timings.update_s;
    if (run.locomotion) env_s += run.locomotion->env_s;
    std::filesystem::remove_all(request.out_dir);
    state.ResumeTiming();
  }
  const double runs = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(updates));
  state.counters["updates_per_run"] = static_cast<double>(updates) / runs;
  state.counters["env_steps_per_run"] = static_cast<double>(env_steps) / runs;
  state.counters["episodes_per_run"] = static_cast<double>(episodes) / runs;
  state.counters["update_share"] = update_s / wall_s;
  if (env_s > 0.0) state.counters["env_share"] = env_s / wall_s;
}

void configure(benchmark::internal::Benchmark* b) { b->Iterations(1)->Unit(benchmark::kSecond); }

BENCHMARK_CAPTURE(training_steps, sac/env1, std::string("sac"), std::string("env1"))->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/hopper, std::string("sac"), std::string("mujoco:hopper"))->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/hopper_velocity, std::string("sac"), std::string("mujoco:hopper-velocity"))
    ->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/walker2d, std::string("sac"), std::string("mujoco:walker2d"))->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/walker2d_velocity, std::string("sac"), std::string("mujoco:walker2d-velocity"))
    ->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/halfcheetah, std::string("sac"), std::string("mujoco:halfcheetah"))
    ->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/halfcheetah_velocity, std::string("sac"),
                  std::string("mujoco:halfcheetah-velocity"))
    ->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/ant, std::string("sac"), std::string("mujoco:ant"))->Apply(configure);
BENCHMARK_CAPTURE(training_steps, sac/ant_velocity, std::string("sac"), std::string("mujoco:ant-velocity"))
    ->Apply(configure);

}  // namespace
}  // namespace uavbench::rl
