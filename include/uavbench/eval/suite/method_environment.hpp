#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {

// Whether a suite's method can run a scene: what its registry entry says
// (an agent: the kinds of environment it runs; a planner: what it needs of
// one) against what the scene's kind offers (rl/agents/environment_kind.hpp).
// nullopt when it can, else why not, for an error line:
// "a planner cannot run the MuJoCo task mujoco:hopper (it plans in a UAV scene)".
// The method's name must be registered (load_suite checks it first).
std::optional<std::string> why_method_cannot_run(const SuiteMethod& method, const std::string& scene);

inline bool method_can_run(const SuiteMethod& method, const std::string& scene) {
  return !why_method_cannot_run(method, scene).has_value();
}

// A learner's budget on `scene`: its episodes or its environment steps,
// whichever the scene's kind counts (the other 0); all 0 for a planner.
struct LearnerBudget {
  int episodes = 0;
  std::uint64_t steps = 0;
};
LearnerBudget learner_budget(const SuiteMethod& method, const std::string& scene);

}  // namespace uavbench
