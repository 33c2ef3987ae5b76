// A fixture for tests/layout, a header: the buffers know no agent and no
// training. The include check must refuse the last two includes.
#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/training/environment.hpp"
