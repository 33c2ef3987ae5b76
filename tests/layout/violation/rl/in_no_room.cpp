// A fixture for tests/layout: a source directly in rl/, beside its rooms,
// which no rule checks. The include check must refuse the file.
#include "uavbench/rl/nn/tensor.hpp"
