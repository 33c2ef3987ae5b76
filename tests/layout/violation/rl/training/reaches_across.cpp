// A fixture for tests/layout: training knows every room of rl, the scene
// and the MuJoCo tasks, but never the planners. The include check must
// refuse the last include only (the file is never compiled).
#include "uavbench/core/error.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/mujoco/mujoco_environment.hpp"
#include "uavbench/rl/nn/mlp.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/training/trainer.hpp"
#include "uavbench/planners/planner.hpp"
