// uavbench._core: the C++ side of `import uavbench` (docs/python.md). The
// Python package (python/uavbench/) wraps it in the Gymnasium API.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "errors.hpp"
#include "uavbench/core/version.hpp"

PYBIND11_MODULE(_core, module) {
  module.doc() = "uavbench's scenes, environment, planners, replay, tracking and policies (docs/python.md)";
  module.attr("__version__") = uavbench::kVersion;
  uavbench::python::register_error_translation(module);
  uavbench::python::bind_scene(module);
  uavbench::python::bind_environment(module);
  uavbench::python::bind_path(module);
  uavbench::python::bind_planners(module);
  uavbench::python::bind_tracking(module);
  uavbench::python::bind_policy(module);
  uavbench::python::bind_mujoco(module);
}
