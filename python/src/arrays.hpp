#pragma once

#include <pybind11/numpy.h>

namespace uavbench::python {

// What the bindings take for numbers from Python: any array-like, converted
// to contiguous float64 (a copy only where the caller's array is not one).
using DoubleArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

}  // namespace uavbench::python
