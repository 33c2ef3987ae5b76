#pragma once

#include "uavbench/env/scene_file.hpp"

namespace uavbench::bench {

// env2 with its nine cylinders replaced by an n x n grid of small ones,
// spread over the same 20 m square, clear of the start and the goal.
inline Scene grid_scene(int per_side) {
  Scene scene = load_scene("env2");
  scene.obstacles.clear();
  const double spacing = 18.0 / (per_side + 1);
  for (int i = 1; i <= per_side; ++i) {
    for (int j = 1; j <= per_side; ++j) scene.obstacles.push_back({1.0 + spacing * i, 1.0 + spacing * j, 0.15});
  }
  return scene;
}

}  // namespace uavbench::bench
