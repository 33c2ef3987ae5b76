// A fixture for tests/layout: the networks know only core, not the buffers
// above them nor any environment. The include check must refuse the last
// two includes (the file is never compiled).
#include "uavbench/core/error.hpp"
#include "uavbench/rl/nn/tensor.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/env/scene.hpp"
