#pragma once

// The environments `uavbench train --scene` can train on, as data: each
// kind is a scene-name prefix ("mujoco:") or the fallback for any other
// name (the UAV scenes: a built-in name or a YAML file), a factory, what it
// can do and the loop settings it trains with by default. A project outside
// the tree adds one in one line, as it adds an agent (agent_registry.hpp):
//
//   static uavbench::rl::EnvironmentRegistration toy{{"toy:", "toy", "a toy task", make_toy}};

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "uavbench/core/settings.hpp"
#include "uavbench/core/settings_file.hpp"
#include "uavbench/rl/training/environment.hpp"

namespace uavbench::rl {

// What an environment kind can do (OMPL's PlannerSpecs is the model):
// callers ask this instead of naming kinds.
struct EnvironmentCapabilities {
  bool goal_conditioned = false;  // some of its scenes have goals (HER can relabel them)
  bool flyable_scene = false;     // its scenes are UAV scenes that planners can fly and demonstrations replay in
};

// How the off-policy loop runs on this kind when the user says nothing, in
// the manner of SB3's OffPolicyAlgorithm: the budget counted in episodes
// (--episodes) or environment steps (--steps), and updates after every
// episode (as many gradient steps as it had steps past the warm-up) or
// after every step (one).
struct LoopDefaults {
  enum class Unit { kEpisode, kStep };
  Unit budget = Unit::kEpisode;
  Unit train_freq = Unit::kEpisode;
};

struct EnvironmentEntry {
  std::string prefix;   // scene names it takes; "" takes every name no other entry does
  std::string kind;     // "uav", "mujoco": for messages and run records
  std::string summary;  // one line for listings
  // A fresh environment of `scene` set up with the loop's settings (those it
  // knows; the rest it ignores). InputError for a scene it does not know.
  std::function<std::unique_ptr<Environment>(const std::string& scene, const SettingList& settings)> make;
  EnvironmentCapabilities capabilities = {};
  LoopDefaults loop = {};
  // Whether `scene` (one of this kind's) has goals; nullptr: as capabilities say.
  std::function<bool(const std::string& scene)> scene_has_goals = nullptr;
};

class EnvironmentRegistry {
 public:
  // Built-ins (the UAV scenes; MuJoCo's tasks where the build has them) first.
  static EnvironmentRegistry& instance();

  // InputError if the prefix is taken, or the entry has no factory or kind.
  void add(EnvironmentEntry entry);
  // The entry whose prefix starts `scene` (the longest), else the fallback.
  const EnvironmentEntry& find(const std::string& scene) const;
  const std::vector<EnvironmentEntry>& entries() const { return entries_; }

 private:
  std::vector<EnvironmentEntry> entries_;
};

// Registers an environment kind at static-initialisation time.
struct EnvironmentRegistration {
  explicit EnvironmentRegistration(EnvironmentEntry entry) { EnvironmentRegistry::instance().add(std::move(entry)); }
};

// find(scene) and its answers, for callers that need one.
const EnvironmentEntry& find_environment(const std::string& scene);
bool scene_has_goals(const std::string& scene);
std::unique_ptr<Environment> make_environment(const std::string& scene, const SettingList& settings = {});

// A loop's settings struct (one with declare(Settings&)) at its defaults,
// then those of `settings` it declares: what a factory reads of the loop's
// settings (the rest belong to the agent or to another kind's loop).
// `declare_args` go on to its declare() after the Settings.
template <typename LoopConfig, typename... DeclareArgs>
LoopConfig known_loop_settings(const SettingList& settings, DeclareArgs... declare_args) {
  LoopConfig config;
  Settings declared;
  config.declare(declared, declare_args...);
  for (const auto& [key, value] : settings) {
    if (declared.has(key)) declared.set(key, value, "train");
  }
  return config;
}

// The built-in entries (rl/training/uav_task.cpp, rl/training/mujoco_task.cpp; rl/training/without_mujoco.cpp in a build without MuJoCo).
EnvironmentEntry uav_environment_entry();
EnvironmentEntry mujoco_environment_entry();

}  // namespace uavbench::rl
