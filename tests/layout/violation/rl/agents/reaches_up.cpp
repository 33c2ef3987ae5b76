// A fixture for tests/layout: an agent learns from batches and knows no
// environment; only training does. The include check must refuse the last
// three includes (the file is never compiled).
#include "uavbench/core/settings.hpp"
#include "uavbench/rl/nn/mlp.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/training/trainer.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/mujoco/mujoco_environment.hpp"
