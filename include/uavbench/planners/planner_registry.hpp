#pragma once

#include <vector>

#include "uavbench/core/registry.hpp"
#include "uavbench/planners/planner.hpp"

namespace uavbench {

// The planners' table (planners/planner_registry.cpp); see core/registry.hpp.
template <>
struct RegistryTraits<Planner> {
  static constexpr const char* kind = "planner";
  static std::vector<Registry<Planner>::Entry> builtins();
};

using PlannerRegistry = Registry<Planner>;
using PlannerRegistration = Registration<Planner>;

}  // namespace uavbench
