#pragma once

#include <cstdint>
#include <optional>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench::rl {

// Exploring starts (the trainer setting `exploring_starts`, off by default,
// not in the paper): with probability `fraction` an episode starts from a
// random (x, y) in the scene's bounds and a random heading, at the start's
// altitude and at rest in yaw, instead of from the scene's start.
//
// The draw depends on (stream_seed, episode) alone, so that a resumed run
// draws the same starts as an uninterrupted one without storing them. A
// drawn start is clear of every obstacle (the collision checker) and of its
// reward margin, and outside the landing square of `goal`; nullopt means
// "the scene's own start", also when 1000 tries found no such point.
std::optional<UavState> draw_exploring_start(const Scene& scene, const CollisionWorld& world, const Goal& goal,
                                             double fraction, std::uint64_t stream_seed, int episode);

// A start on a demonstration moved off its line (the trainer settings
// `demo_start_jitter` and `demo_start_heading_jitter`, ours, off by
// default): (x, y) by a uniform offset of up to `position` [m] on each axis
// and the heading by up to `heading` [rad]. The learner's final approach
// otherwise only ever starts from the one line it flies, and fails from a
// line a few decimetres beside it (docs/learners.md, "Jittered starts").
// Drawn from (stream_seed, episode) alone, as above. A moved start stays in
// the scene's bounds, clear of every obstacle and outside the landing
// square; it may lie in an obstacle's reward margin, as the demonstration
// itself does. `start` itself at 0, 0 (nothing drawn), and when 100 tries
// found no such point.
UavState jitter_start(const Scene& scene, const CollisionWorld& world, const Goal& goal, const UavState& start,
                      double position, double heading, std::uint64_t stream_seed, int episode);

// The share of the jitter a start gets with a ramp (the trainer setting
// `demo_start_jitter_ramp`, ours): growing linearly with the start's
// horizontal distance from the goal, from 0 at the goal to 1 at `ramp`
// metres and beyond; 1 everywhere at ramp 0. Near the goal an offset leaves
// too little of the flight to correct it: at the reverse curriculum's first
// starts, four metres out, jittered starts landed half as often as on-line
// ones or less (docs/learners.md, "Jittered starts").
double jitter_share(const UavState& start, const Goal& goal, double ramp);

}  // namespace uavbench::rl
