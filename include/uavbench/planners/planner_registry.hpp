#pragma once

#include <vector>

#include "uavbench/core/registry.hpp"
#include "uavbench/planners/planner.hpp"

namespace uavbench {

// What a planner needs of the environment it plans in, stated in its entry
// (core/registry.hpp). Planner::plan takes a UAV scene, so every planner
// needs one (a MuJoCo task has none); the suite checks what the scene's
// kind offers against this.
template <>
struct Capabilities<Planner> {
  bool needs_uav_scene = true;
  bool needs_goal_region = true;  // plans to the scene's landing square; false: flies without aiming at one
};

// The planners' table (planners/planner_registry.cpp); see core/registry.hpp.
template <>
struct RegistryTraits<Planner> {
  static constexpr const char* kind = "planner";
  static std::vector<Registry<Planner>::Entry> builtins();
};

using PlannerRegistry = Registry<Planner>;
using PlannerRegistration = Registration<Planner>;
using PlannerCapabilities = Capabilities<Planner>;

}  // namespace uavbench
