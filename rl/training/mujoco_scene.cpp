// The MuJoCo scenes' names (mujoco_scene.hpp): what the environment
// registry, the suite and `eval` read of a mujoco:TASK[-velocity] scene
// before anything trains.
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/mujoco/locomotion_task.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"

namespace uavbench::rl {

namespace {

constexpr const char* kPrefix = "mujoco:";
constexpr const char* kVelocitySuffix = "-velocity";

}  // namespace

void check_locomotion_settings(const std::string& agent, const SettingList& settings) {
  check_step_loop_settings(agent, settings);
}

LocomotionScene parse_locomotion_scene(const std::string& scene) {
  if (scene.rfind(kPrefix, 0) != 0) throw InputError("scene '" + scene + "' is not a MuJoCo task (mujoco:TASK)");
  LocomotionScene parsed;
  parsed.task = scene.substr(std::string(kPrefix).size());
  const std::string suffix = kVelocitySuffix;
  if (parsed.task.size() > suffix.size() && parsed.task.compare(parsed.task.size() - suffix.size(), suffix.size(), suffix) == 0) {
    parsed.velocity_goal = true;
    parsed.task.resize(parsed.task.size() - suffix.size());
  }
  std::string known;
  for (const std::string& name : mujoco::locomotion_task_names()) {
    if (name == parsed.task) return parsed;
    known += (known.empty() ? "" : ", ") + std::string(kPrefix) + name;
  }
  throw InputError("scene '" + scene + "': no such MuJoCo task (known: " + known + ", each also with " + suffix + ")");
}

bool have_mujoco() { return true; }

std::string locomotion_model_xml(const std::string& scene) {
  return mujoco::find_locomotion_task(parse_locomotion_scene(scene).task).model_xml();
}

}  // namespace uavbench::rl
