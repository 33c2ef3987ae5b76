#pragma once

// Tests that need the MuJoCo tasks skip in a build without them
// (-DUAVBENCH_MUJOCO=OFF).
#include <gtest/gtest.h>

#include "uavbench/rl/training/mujoco_scene.hpp"

#define UAVBENCH_SKIP_WITHOUT_MUJOCO()                                                            \
  do {                                                                                            \
    if (!::uavbench::rl::have_mujoco()) GTEST_SKIP() << "this build has no MuJoCo (-DUAVBENCH_MUJOCO=OFF)"; \
  } while (false)
