#include "uavbench/rl/agents/environment_kind.hpp"

namespace uavbench::rl {

namespace {

// In the order of the enum.
const EnvironmentKindTraits kTraits[] = {
    {EnvironmentKind::kUavScene, "UAV scene", true, true, TrainingBudget::kEpisodes},
    {EnvironmentKind::kMujocoTask, "MuJoCo task", false, false, TrainingBudget::kEnvironmentSteps},
    {EnvironmentKind::kMujocoGoalTask, "MuJoCo velocity-goal task", false, true, TrainingBudget::kEnvironmentSteps},
};

}  // namespace

const EnvironmentKindTraits& environment_kind_traits(EnvironmentKind kind) { return kTraits[static_cast<int>(kind)]; }

const std::vector<EnvironmentKind>& environment_kinds() {
  static const std::vector<EnvironmentKind> kinds = [] {
    std::vector<EnvironmentKind> all;
    for (const EnvironmentKindTraits& traits : kTraits) all.push_back(traits.kind);
    return all;
  }();
  return kinds;
}

std::string environment_kinds_in_words(const std::vector<EnvironmentKind>& kinds) {
  std::string words;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    words += (i == 0 ? "" : i + 1 == kinds.size() ? " and " : ", ") + std::string(environment_kind_traits(kinds[i]).name) + "s";
  }
  return words.empty() ? "no kind of environment" : words;
}

std::vector<EnvironmentKind> goal_conditioned_environment_kinds() {
  std::vector<EnvironmentKind> kinds;
  for (const EnvironmentKindTraits& traits : kTraits) {
    if (traits.goals) kinds.push_back(traits.kind);
  }
  return kinds;
}

}  // namespace uavbench::rl
