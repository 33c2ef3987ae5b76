#pragma once

#include <pybind11/numpy.h>

#include "uavbench/env/path.hpp"

namespace uavbench::python {

// The arrays of a path: t [N], states [N, 5], tau [N] (the last 0).
pybind11::array_t<double> path_times(const Path& path);
pybind11::array_t<double> path_states(const Path& path);
pybind11::array_t<double> path_torques(const Path& path);

}  // namespace uavbench::python
