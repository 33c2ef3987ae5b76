#pragma once

#include <string>
#include <vector>

#include "uavbench/env/path.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

// What flying a torque sequence through a scene gives, scored exactly as the
// environment scores an agent.
struct Flight {
  Path path;                    // every visited state, start to terminal
  std::vector<double> rewards;  // r(s_t, g) for each state of `path`
  std::vector<bool> in_landing; // per state
  std::vector<bool> collision;  // per state (FCL)
  double total_return = 0.0;    // sum of `rewards` (the paper's R)
  int steps = 0;                // transitions flown
  bool success = false;         // ended in the landing square
  bool collided = false;        // any state collided
  int collision_steps = 0;      // states that collided
  double min_clearance = 0.0;   // smallest FCL clearance along the path
};

// Flies `torques` (clipped; missing ones are 0) from `start` towards `goal`
// until a terminal state. Always ends: z falls by v2 dt every step.
Flight fly(const Scene& scene, const UavState& start, const Goal& goal, const std::vector<double>& torques);

// Flies from the scene's nominal start and goal.
Flight fly(const Scene& scene, const std::vector<double>& torques);

// Re-scores a path: replays its torques from its first state towards the
// scene's nominal goal.
Flight replay(const Scene& scene, const Path& path);

// A path file that is to be flown in `scene` (eval --path, demonstrations):
// sampled at the scene's dt (check_path_sampling) and starting where the
// scene starts (inside its start ranges, to rounding). InputError naming
// `origin` otherwise. The start matters beyond scoring: a flight ends when
// it comes down, so one from far above the scene would fly for ever.
void check_path_for_scene(const Path& path, const Scene& scene, const std::string& origin);

// Largest difference between two paths' states, sample by sample; +infinity
// when their lengths differ. Used to check that a producer's path replays.
double max_state_difference(const Path& a, const Path& b);

}  // namespace uavbench
