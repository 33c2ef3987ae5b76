#pragma once

#include <string>
#include <vector>

namespace uavbench::rl {

// The kinds of environment a method can meet, told apart in this one place
// by the scene's name, so that the suite, the report and the commands ask
// what a kind offers instead of testing names (docs/suites.md, "What a
// method can run").
enum class EnvironmentKind {
  kUavScene,        // a UAV scene (built-in name or YAML file): the paper's task
  kMujocoTask,      // mujoco:TASK, a locomotion task without goals (docs/mujoco.md)
  kMujocoGoalTask,  // mujoco:TASK-velocity: a target velocity per episode, its goal-conditioned form
};

// What a learner's budget counts on a kind of environment.
enum class TrainingBudget { kEpisodes, kEnvironmentSteps };

// What a kind of environment offers: methods state what they need of it
// (their registry entries), and the suite and the report read this.
struct EnvironmentKindTraits {
  EnvironmentKind kind;
  const char* name;  // for messages and listings: "UAV scene", "MuJoCo task", "MuJoCo velocity-goal task"
  // A UAV scene to plan in, replay a path in, track with the hexarotor,
  // draw queries and demonstrations from: what planners and the eval step need.
  bool uav_scene;
  bool goals;  // goal-conditioned: hindsight relabelling has goals to relabel
  TrainingBudget budget;
};

// The kind of a scene as `train --scene` and suite files name it, from the
// environment registry's entry for it (environment_registry.hpp): a
// flyable scene is a UAV scene, any other kind a task with or without
// goals. A MuJoCo name with an unknown task is an InputError.
EnvironmentKind environment_kind(const std::string& scene);

const EnvironmentKindTraits& environment_kind_traits(EnvironmentKind kind);
inline const EnvironmentKindTraits& environment_kind_traits(const std::string& scene) {
  return environment_kind_traits(environment_kind(scene));
}

// Every kind, in the order above.
const std::vector<EnvironmentKind>& environment_kinds();
// The kinds with goals: where an agent that relabels goals (HER) can run.
std::vector<EnvironmentKind> goal_conditioned_environment_kinds();

// "UAV scenes and MuJoCo velocity-goal tasks", for messages and listings.
std::string environment_kinds_in_words(const std::vector<EnvironmentKind>& kinds);

}  // namespace uavbench::rl
