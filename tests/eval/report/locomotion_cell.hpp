#pragma once

#include <cstdint>
#include <string>

#include "uavbench/eval/suite/suite_results.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"

namespace uavbench::report {

// A learner's cell on a MuJoCo task (mujoco:TASK[-velocity]) as the report
// reads it (the scene parsed as read_locomotion_result parses it), with
// nothing measured yet: each test of the MuJoCo section
// fills in the numbers it checks.
inline CellResult locomotion_cell(const std::string& agent, const std::string& scene, std::uint64_t seed) {
  CellResult c;
  c.method = agent;
  c.kind = "learner";
  c.name = agent;
  c.scene = scene;
  c.seed = seed;
  const rl::LocomotionScene parsed = rl::parse_locomotion_scene(scene);
  LocomotionCellResult l;
  l.task = parsed.task;
  l.velocity_goal = parsed.velocity_goal;
  c.locomotion = l;
  return c;
}

}  // namespace uavbench::report
