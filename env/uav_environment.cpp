#include "uavbench/env/uav_environment.hpp"

#include <cmath>
#include <random>

#include "uavbench/core/error.hpp"
#include "uavbench/env/kinematics.hpp"
#include "uavbench/env/reward.hpp"

namespace uavbench {

namespace {

double draw(const Range& r, std::mt19937_64& rng) {
  if (r.is_fixed()) return r.lo;
  return std::uniform_real_distribution<double>(r.lo, r.hi)(rng);
}

}  // namespace

UavEnvironment::UavEnvironment(Scene scene)
    : scene_(std::move(scene)), world_(scene_), state_(scene_.start.nominal()), goal_(scene_.goal.nominal()) {}

const UavState& UavEnvironment::reset(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const StartSpec& s = scene_.start;
  const UavState start{draw(s.x, rng), draw(s.y, rng), draw(s.z, rng), draw(s.psi, rng), draw(s.psi_dot, rng)};
  const Goal goal{draw(scene_.goal.x, rng), draw(scene_.goal.y, rng)};
  return reset_to(start, goal);
}

namespace {

// FCL calls a NaN state a collision and the reward of one is NaN: a
// non-finite number is refused where it enters, never scored.
bool finite(const UavState& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && std::isfinite(s.psi) && std::isfinite(s.psi_dot);
}

}  // namespace

const UavState& UavEnvironment::reset_to(const UavState& start, const Goal& goal) {
  if (!finite(start) || !std::isfinite(goal.x) || !std::isfinite(goal.y)) {
    throw InputError("scene " + scene_.name + ": a start or goal with a non-finite coordinate");
  }
  state_ = start;
  goal_ = goal;
  steps_ = 0;
  return state_;
}

StepResult UavEnvironment::step(double tau) {
  if (!std::isfinite(tau)) {
    throw InputError("scene " + scene_.name + ": torque " + std::to_string(tau) + " at step " + std::to_string(steps_) +
                     " is not a finite number (a diverged or corrupt policy?)");
  }
  state_ = step_kinematics(scene_.kinematics, state_, clip_torque(scene_.kinematics, tau));
  ++steps_;
  const bool collision = world_.collides(state_);
  const bool landed = in_landing_square(scene_.landing, state_, goal_);
  const bool done = landed || reached_ground(state_) || (collision && scene_.terminate_on_collision);
  return {state_, scene_reward(scene_, state_, goal_), done, landed, collision};
}

double UavEnvironment::reward(const UavState& s, const Goal& g) const { return scene_reward(scene_, s, g); }

bool UavEnvironment::success(const UavState& s, const Goal& g) const {
  return in_landing_square(scene_.landing, s, g);
}

bool UavEnvironment::done(const UavState& s, const Goal& g) const {
  return success(s, g) || reached_ground(s) || (scene_.terminate_on_collision && world_.collides(s));
}

}  // namespace uavbench
