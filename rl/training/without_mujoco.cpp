// A build without MuJoCo (-DUAVBENCH_MUJOCO=OFF): the mujoco:TASK scenes
// are still recognised, so that what names one gets a line that says why
// it cannot run here rather than "no such scene file". What the MuJoCo
// files define for the rest of the tree (rl/training/mujoco_task.cpp,
// rl/training/mujoco_scene.cpp) is this refusal.
#include <memory>
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"

namespace uavbench::rl {

namespace {

[[noreturn]] void refuse(const std::string& scene) {
  throw InputError("scene '" + scene +
                   "': this uavbench was built without MuJoCo (-DUAVBENCH_MUJOCO=OFF); rebuild with "
                   "-DUAVBENCH_MUJOCO=ON (Debian's libmujoco-dev) to run MuJoCo tasks");
}

}  // namespace

void check_locomotion_settings(const std::string&, const SettingList&) { refuse("mujoco:"); }

bool have_mujoco() { return false; }

LocomotionScene parse_locomotion_scene(const std::string& scene) { refuse(scene); }

std::string locomotion_model_xml(const std::string& scene) { refuse(scene); }

EnvironmentEntry mujoco_environment_entry() {
  EnvironmentEntry entry;
  entry.prefix = "mujoco:";
  entry.kind = "mujoco";
  entry.summary = "MuJoCo locomotion tasks: not in this build (-DUAVBENCH_MUJOCO=OFF)";
  entry.make = [](const std::string& scene, const SettingList&) -> std::unique_ptr<Environment> { refuse(scene); };
  entry.capabilities = {/*goal_conditioned=*/true, /*flyable_scene=*/false};
  entry.loop = {LoopDefaults::Unit::kStep, LoopDefaults::Unit::kStep};
  entry.scene_has_goals = [](const std::string& scene) -> bool { refuse(scene); };
  return entry;
}

}  // namespace uavbench::rl
