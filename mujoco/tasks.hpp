#pragma once

// The four built-in tasks, one file each; locomotion_tasks.cpp lists them.

#include "uavbench/mujoco/locomotion_task.hpp"

namespace uavbench::mujoco::detail {

const LocomotionTask& hopper_task();       // hopper.cpp
const LocomotionTask& walker2d_task();     // walker2d.cpp
const LocomotionTask& halfcheetah_task();  // halfcheetah.cpp
const LocomotionTask& ant_task();          // ant.cpp

}  // namespace uavbench::mujoco::detail
