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

}  // namespace uavbench::rl
