#include "uavbench/rl/training/environment_registry.hpp"

#include "uavbench/core/error.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"

namespace uavbench::rl {

EnvironmentRegistry& EnvironmentRegistry::instance() {
  static EnvironmentRegistry registry = [] {
    EnvironmentRegistry r;
    r.add(uav_environment_entry());
    r.add(mujoco_environment_entry());
    return r;
  }();
  return registry;
}

void EnvironmentRegistry::add(EnvironmentEntry entry) {
  if (entry.kind.empty()) throw InputError("cannot register an environment without a kind");
  if (!entry.make) throw InputError("environment '" + entry.kind + "': no factory");
  for (const EnvironmentEntry& e : entries_) {
    if (e.prefix == entry.prefix) {
      throw InputError("environment '" + entry.kind + "': scene prefix '" + entry.prefix + "' is already taken by '" +
                       e.kind + "'");
    }
  }
  entries_.push_back(std::move(entry));
}

const EnvironmentEntry& EnvironmentRegistry::find(const std::string& scene) const {
  const EnvironmentEntry* found = nullptr;
  for (const EnvironmentEntry& e : entries_) {
    if (e.prefix.empty() || scene.rfind(e.prefix, 0) != 0) continue;
    if (!found || e.prefix.size() > found->prefix.size()) found = &e;
  }
  if (found) return *found;
  for (const EnvironmentEntry& e : entries_) {
    if (e.prefix.empty()) return e;
  }
  std::string known;
  for (const EnvironmentEntry& e : entries_) known += (known.empty() ? "" : ", ") + e.prefix + "...";
  throw InputError("scene '" + scene + "': no environment takes it (known: " + known + ")");
}

const EnvironmentEntry& find_environment(const std::string& scene) {
  return EnvironmentRegistry::instance().find(scene);
}

bool scene_has_goals(const std::string& scene) {
  const EnvironmentEntry& entry = find_environment(scene);
  return entry.scene_has_goals ? entry.scene_has_goals(scene) : entry.capabilities.goal_conditioned;
}

std::unique_ptr<Environment> make_environment(const std::string& scene, const SettingList& settings) {
  return find_environment(scene).make(scene, settings);
}

// What environment_kind.hpp names of an entry: a flyable scene is a UAV
// scene, any other kind a task with or without goals.
EnvironmentKind environment_kind(const std::string& scene) {
  if (find_environment(scene).capabilities.flyable_scene) return EnvironmentKind::kUavScene;
  return scene_has_goals(scene) ? EnvironmentKind::kMujocoGoalTask : EnvironmentKind::kMujocoTask;
}

}  // namespace uavbench::rl
