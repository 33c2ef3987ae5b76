#pragma once

#include <cstdint>
#include <random>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

struct StepResult {
  UavState state;     // s_{t+1}
  double reward;      // r(s_{t+1}, g)
  bool done;          // s_{t+1} is terminal
  bool success;       // s_{t+1} is in the landing square
  bool collision;     // the body sphere at s_{t+1} touches an obstacle (FCL)
};

// The goal-conditioned UAV environment of the paper (Section III).
//
// Conventions (docs/scene.md, "Dynamics, reward, termination"): a transition
// (s_t, tau_t, s_{t+1}) carries r(s_{t+1}, g) and done(s_{t+1}, g); an
// episode's reported return is sum_{t=0..T} r(s_t, g) over every visited
// state, the start included, which is what start_reward() + the step rewards
// add up to.
class UavEnvironment {
 public:
  explicit UavEnvironment(Scene scene);

  // Starts an episode: start and goal are drawn from the scene's ranges with
  // this seed (a fixed scene ignores it). Returns the start state.
  const UavState& reset(std::uint64_t seed);
  // Starts an episode from a given state and goal.
  const UavState& reset_to(const UavState& start, const Goal& goal);

  // Applies the torque (clipped to the scene's bounds) and advances one step.
  StepResult step(double tau);

  const UavState& state() const { return state_; }
  const Goal& goal() const { return goal_; }
  const Scene& scene() const { return scene_; }
  const CollisionWorld& collision_world() const { return world_; }
  int steps_taken() const { return steps_; }

  // Reward of the start state: the t = 0 term of the reported return.
  double start_reward() const { return reward(state_, goal_); }

  // Pure functions of (state, goal), for hindsight relabelling.
  double reward(const UavState& s, const Goal& g) const;
  bool success(const UavState& s, const Goal& g) const;
  bool done(const UavState& s, const Goal& g) const;

 private:
  Scene scene_;
  CollisionWorld world_;
  UavState state_;
  Goal goal_;
  int steps_ = 0;
};

}  // namespace uavbench
