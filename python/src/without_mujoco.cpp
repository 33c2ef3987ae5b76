// A build without the MuJoCo tasks (-DUAVBENCH_MUJOCO=OFF): the module says
// so, and uavbench.make("mujoco:TASK") refuses with one line.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"

namespace uavbench::python {

void bind_mujoco(pybind11::module_& module) {
  module.attr("have_mujoco") = false;
  module.def("locomotion_task_names", [] { return std::vector<std::string>{}; });
}

}  // namespace uavbench::python
