#include "uavbench/rl/training/exploring_start.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "uavbench/env/reward.hpp"

namespace uavbench::rl {

std::optional<UavState> draw_exploring_start(const Scene& scene, const CollisionWorld& world, const Goal& goal,
                                             double fraction, std::uint64_t stream_seed, int episode) {
  if (fraction <= 0.0) return std::nullopt;
  std::mt19937_64 rng(stream_seed + static_cast<std::uint64_t>(episode));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(rng) >= fraction) return std::nullopt;
  UavState start = scene.start.nominal();
  start.psi_dot = 0.0;
  constexpr int kTries = 1000;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    start.x = scene.bounds.x.lo + unit(rng) * (scene.bounds.x.hi - scene.bounds.x.lo);
    start.y = scene.bounds.y.lo + unit(rng) * (scene.bounds.y.hi - scene.bounds.y.lo);
    start.psi = (2.0 * unit(rng) - 1.0) * M_PI;
    // The margin alone is not enough: it can be thinner than the body, and
    // a scene may set its penalty to 0.
    if (!world.collides(start) && reward_terms::obstacle_penalty(scene.reward, scene.obstacles, start) == 0.0 &&
        !in_landing_square(scene.landing, start, goal)) {
      return start;
    }
  }
  return std::nullopt;
}

UavState jitter_start(const Scene& scene, const CollisionWorld& world, const Goal& goal, const UavState& start,
                      double position, double heading, std::uint64_t stream_seed, int episode) {
  if (position <= 0.0 && heading <= 0.0) return start;
  std::mt19937_64 rng(stream_seed + static_cast<std::uint64_t>(episode));
  std::uniform_real_distribution<double> symmetric(-1.0, 1.0);
  constexpr int kTries = 100;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    UavState moved = start;
    moved.x += position * symmetric(rng);
    moved.y += position * symmetric(rng);
    moved.psi = std::remainder(start.psi + heading * symmetric(rng), 2.0 * M_PI);
    if (scene.bounds.x.contains(moved.x) && scene.bounds.y.contains(moved.y) && !world.collides(moved) &&
        !in_landing_square(scene.landing, moved, goal)) {
      return moved;
    }
  }
  return start;
}

double jitter_share(const UavState& start, const Goal& goal, double ramp) {
  if (ramp <= 0.0) return 1.0;
  return std::min(1.0, std::hypot(start.x - goal.x, start.y - goal.y) / ramp);
}

}  // namespace uavbench::rl
