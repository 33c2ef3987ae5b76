// Speed of the tracking half of the evaluation harness: one RK4 step of the
// hexarotor, one control tick, a whole env1 path. Measured here, never
// asserted in tests (docs/conventions.md, "Speed is measured, not asserted").
#include <cmath>

#include <benchmark/benchmark.h>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/tracking/backstepping_controller.hpp"
#include "uavbench/eval/tracking/hexarotor_model.hpp"
#include "uavbench/eval/tracking/path_reference.hpp"
#include "uavbench/eval/tracking/path_tracker.hpp"

namespace uavbench::eval {
namespace {

// A gently curving env1 path of 200 steps (20 s of flight).
Path curving_path(const Scene& scene) {
  std::vector<double> torques;
  for (int k = 0; k < 200; ++k) torques.push_back(0.3 * std::sin(0.15 * k));
  return fly(scene, torques).path;
}

void BM_HexarotorRk4Step(benchmark::State& state) {
  const HexarotorModel model{HexarotorParams{}};
  HexarotorState x;
  x.rotor_speeds.setConstant(model.hover_rotor_speed());
  const RotorVector command = x.rotor_speeds;
  for (auto _ : state) {
    model.step(command, 1e-3, &x);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HexarotorRk4Step);

void BM_BacksteppingTick(benchmark::State& state) {
  const HexarotorParams params;
  BacksteppingController controller(params, ControllerGains{}, ControlMode::kCascade);
  const PathReference reference(curving_path(load_scene("env1")));
  ReferencePoint ref;
  reference.evaluate(5.0, &ref);
  HexarotorState x = controller.state_on_reference(ref);
  x.position.x() += 0.01;
  ControlOutput out;
  for (auto _ : state) {
    controller.compute(ref, x, 0.004, &out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BacksteppingTick);

void BM_PathReferenceBuild(benchmark::State& state) {
  const Path path = curving_path(load_scene("env1"));
  for (auto _ : state) {
    PathReference reference(path);
    benchmark::DoNotOptimize(reference);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(path.size()));
}
BENCHMARK(BM_PathReferenceBuild);

// A whole path: 20 s at 250 Hz control and 1 kHz RK4, FCL checks each tick.
// "items" are control ticks.
void BM_TrackCurvingEnv1Path(benchmark::State& state) {
  const Scene scene = load_scene("env2");  // obstacles, so FCL is queried
  const PathReference reference(curving_path(scene));
  const CollisionWorld world(scene);
  const PathTracker tracker(HexarotorParams{}, TrackerOptions{});
  TrackingResult result;
  for (auto _ : state) {
    tracker.track(reference, &world, &result);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations() * result.control_ticks);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(result.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrackCurvingEnv1Path)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavbench::eval
