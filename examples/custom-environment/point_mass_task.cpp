// point-mass:reach, an environment registered from outside the uavbench
// tree. This file is the whole task; CMakeLists.txt links it with
// uavbench::cli_main, which makes the program a full `uavbench` whose
// `train` also takes --scene point-mass:reach (docs/adding-an-environment.md).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "uavbench/core/error.hpp"
#include "uavbench/rl/training/environment.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace {

using namespace uavbench::rl;
using uavbench::SettingList;

// A unit point mass on a line, pushed by a bounded force, that has to come
// to rest at the origin. State (x, v), action a in [-1, 1], explicit Euler
// with step dt:
//
//   x' = x + v dt          v' = v + a dt
//   r(s', a) = -(x'² + 0.1 v'² + 0.01 a²)
//
// An episode starts at rest at x0 ~ U(-1, 1) and ends only at the time limit
// (truncated, so the critic bootstraps); it never terminates. Doing nothing
// from x0 = 1 scores about -max_episode_steps; the optimum is a few tens.
class PointMassReach final : public Environment {
 public:
  static constexpr double kDt = 0.05;

  explicit PointMassReach(int max_episode_steps) : max_episode_steps_(max_episode_steps) {}

  int observation_size() const override { return 2; }
  int action_size() const override { return 1; }

  void reset(std::uint64_t seed, float* observation) override {
    std::mt19937_64 generator(seed);  // the episode's randomness comes from its seed alone
    x_ = std::uniform_real_distribution<double>(-1.0, 1.0)(generator);
    v_ = 0.0;
    steps_ = 0;
    observe(observation);
  }

  EnvironmentStep step(const float* action, float* observation, double* info) override {
    const double a = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
    x_ += v_ * kDt;
    v_ += a * kDt;
    ++steps_;
    observe(observation);
    info[0] = std::abs(x_);
    return {-(x_ * x_ + 0.1 * v_ * v_ + 0.01 * a * a), /*terminated=*/false,
            /*truncated=*/steps_ >= max_episode_steps_};
  }

  // Averaged over each evaluation episode by the loop's evaluation.
  std::vector<std::string> info_names() const override { return {"distance"}; }

 private:
  void observe(float* observation) const {
    observation[0] = static_cast<float>(x_);
    observation[1] = static_cast<float>(v_);
  }

  int max_episode_steps_;
  double x_ = 0.0, v_ = 0.0;
  int steps_ = 0;
};

std::unique_ptr<Environment> make_point_mass(const std::string& scene, const SettingList& settings) {
  if (scene != "point-mass:reach") {
    throw uavbench::InputError("scene '" + scene + "': no such point-mass task (known: point-mass:reach)");
  }
  // The time limit is the step loop's max_episode_steps (--set max_episode_steps=N).
  const TrainerConfig loop = known_loop_settings<TrainerConfig>(settings, LoopDefaults::Unit::kStep);
  return std::make_unique<PointMassReach>(loop.max_episode_steps);
}

// Trained like the MuJoCo tasks: a budget of environment steps (--steps),
// one gradient step after every environment step past the warm-up.
const EnvironmentRegistration registration{{
    "point-mass:",
    "point-mass",
    "a point mass that comes to rest at the origin: point-mass:reach (examples/custom-environment)",
    make_point_mass,
    /*capabilities=*/{/*goal_conditioned=*/false, /*flyable_scene=*/false},
    /*loop=*/{LoopDefaults::Unit::kStep, LoopDefaults::Unit::kStep},
    /*scene_has_goals=*/nullptr,  // none has: as its capabilities say
}};

}  // namespace
