// A fixture for tests/layout: the scene may not know the learners. The
// include check must refuse this file (it is never compiled).
#include "uavbench/env/scene.hpp"
#include "uavbench/rl/agents/sac.hpp"
