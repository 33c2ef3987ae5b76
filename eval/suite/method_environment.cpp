#include "uavbench/eval/suite/method_environment.hpp"

#include "uavbench/planners/planner_registry.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"

namespace uavbench {

std::optional<std::string> why_method_cannot_run(const SuiteMethod& method, const std::string& scene) {
  const rl::EnvironmentKindTraits& offered = rl::environment_kind_traits(scene);
  const std::string what = std::string(offered.name) + " " + scene;
  if (method.kind == SuiteMethod::Kind::kPlanner) {
    const PlannerCapabilities& needs = PlannerRegistry::instance().find(method.name).capabilities;
    if (needs.needs_uav_scene && !offered.uav_scene) return "a planner cannot run the " + what + " (it plans in a UAV scene)";
    if (needs.needs_goal_region && !offered.goals) return "planner '" + method.name + "' plans to a goal, and the " + what + " has none";
    return std::nullopt;
  }
  const rl::AgentCapabilities& runs = rl::AgentRegistry::instance().find(method.name).capabilities;
  if (runs.runs(offered.kind)) return std::nullopt;
  return "agent '" + method.name + "' cannot run the " + what + " (it runs " + rl::environment_kinds_in_words(runs.environment_kinds) + ")";
}

LearnerBudget learner_budget(const SuiteMethod& method, const std::string& scene) {
  LearnerBudget budget;
  if (method.kind != SuiteMethod::Kind::kLearner) return budget;
  if (rl::environment_kind_traits(scene).budget == rl::TrainingBudget::kEnvironmentSteps) {
    budget.steps = method.steps;
  } else {
    budget.episodes = method.episodes;
  }
  return budget;
}

}  // namespace uavbench
