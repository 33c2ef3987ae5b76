#pragma once

// The names of the MuJoCo tasks' scenes, as `uavbench train --scene`, the
// suite and `eval` spell them: mujoco:hopper, mujoco:walker2d,
// mujoco:halfcheetah, mujoco:ant, and each with "-velocity", its
// velocity-goal form (mujoco/velocity_goal.hpp), whose HER relabels the
// target velocity (docs/mujoco.md). They train in the one loop
// (trainer.hpp) as their registry entry (rl/training/mujoco_task.cpp) says: counted
// in environment steps, one gradient step after every step. This header
// needs no MuJoCo: a build without it (-DUAVBENCH_MUJOCO=OFF) refuses every
// such scene with one line saying how it was built (rl/training/without_mujoco.cpp).

#include <string>

#include "uavbench/core/settings.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {

// A MuJoCo scene name: "mujoco:TASK" or "mujoco:TASK-velocity".
struct LocomotionScene {
  std::string task;
  bool velocity_goal = false;
};
// Whether this build has the MuJoCo tasks (CMake's UAVBENCH_MUJOCO).
bool have_mujoco();
LocomotionScene parse_locomotion_scene(const std::string& scene);  // InputError naming the tasks
// The MJCF text of the scene's task: what a suite's cell digests, since a
// new build may change the model built into the program.
std::string locomotion_model_xml(const std::string& scene);

// The InputError train() would throw for `settings` with `agent` on a
// MuJoCo task (check_step_loop_settings(); in a build without MuJoCo, the refusal).
void check_locomotion_settings(const std::string& agent, const SettingList& settings);

}  // namespace uavbench::rl
