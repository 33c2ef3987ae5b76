#pragma once

// One binding function per concept (python/src/*_binding.cpp), called by
// the module's entry point (module.cpp).

#include <pybind11/pybind11.h>

namespace uavbench::python {

void bind_scene(pybind11::module_& module);
void bind_environment(pybind11::module_& module);
void bind_path(pybind11::module_& module);
void bind_planners(pybind11::module_& module);
void bind_tracking(pybind11::module_& module);
void bind_policy(pybind11::module_& module);
void bind_mujoco(pybind11::module_& module);  // mujoco_binding.cpp, or without_mujoco.cpp

}  // namespace uavbench::python
