#pragma once

#include <cstdint>
#include <string>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// A learner's cell on a MuJoCo task (mujoco:TASK[-velocity]) as the report
// reads it, with nothing measured yet: each test of the MuJoCo section
// fills in the numbers it checks.
inline CellResult locomotion_cell(const std::string& agent, const std::string& scene, std::uint64_t seed) {
  CellResult c;
  c.method = agent;
  c.kind = "learner";
  c.name = agent;
  c.scene = scene;
  c.seed = seed;
  LocomotionCellResult l;
  l.task = scene.substr(std::string("mujoco:").size());
  l.velocity_goal = l.task.ends_with("-velocity");
  if (l.velocity_goal) l.task.resize(l.task.size() - std::string("-velocity").size());
  c.locomotion = l;
  return c;
}

}  // namespace uavbench::report
