// Scenes in Python: uavbench._core.Scene, what the environment, the
// planners and replay take (docs/python.md, "Scenes").
#include "scene_binding.hpp"

#include <filesystem>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "errors.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene_file.hpp"

namespace py = pybind11;

namespace uavbench::python {

Scene load_scene_argument(const std::string& name_or_path) {
  try {
    return load_scene(name_or_path);
  } catch (const InputError& e) {
    // A file name that names nothing: the same words, as a missing file (a
    // bare name that is not built in stays bad input).
    const std::filesystem::path path(name_or_path);
    const bool names_a_file = path.has_parent_path() || path.extension() == ".yaml" || path.extension() == ".yml";
    std::error_code ignored;
    if (names_a_file && !std::filesystem::exists(path, ignored)) throw MissingFile(e.what());
    throw;
  }
}

namespace {

py::tuple range_tuple(const Range& range) { return py::make_tuple(range.lo, range.hi); }

// (count, 3): x, y, radius of every cylinder.
py::array_t<double> obstacle_array(const Scene& scene) {
  py::array_t<double> out({static_cast<py::ssize_t>(scene.obstacles.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const auto row = static_cast<py::ssize_t>(i);
    view(row, 0) = scene.obstacles[i].x;
    view(row, 1) = scene.obstacles[i].y;
    view(row, 2) = scene.obstacles[i].radius;
  }
  return out;
}

}  // namespace

void bind_scene(py::module_& module) {
  py::class_<Scene>(module, "Scene", "A UAV scene: a built-in name or a scene YAML file (docs/scene.md)")
      .def_readonly("name", &Scene::name)
      .def_property_readonly("yaml", [](const Scene& s) { return scene_to_yaml(s); },
                             "YAML that loads back to the same scene (`uavbench scene show`)")
      .def_property_readonly("randomised", [](const Scene& s) { return is_randomised(s); },
                             "Whether starts or goals are drawn per episode")
      .def_property_readonly("dt", [](const Scene& s) { return s.kinematics.dt; })
      .def_property_readonly("torque_bounds", [](const Scene& s) { return py::make_tuple(s.kinematics.tau_min, s.kinematics.tau_max); })
      .def_property_readonly("max_steps", &Scene::max_steps, "Longest episode: z falls by v2 dt every step")
      .def_property_readonly("start_ranges", [](const Scene& s) {
        py::dict ranges;
        ranges["x"] = range_tuple(s.start.x);
        ranges["y"] = range_tuple(s.start.y);
        ranges["z"] = range_tuple(s.start.z);
        ranges["psi"] = range_tuple(s.start.psi);
        ranges["psi_dot"] = range_tuple(s.start.psi_dot);
        return ranges;
      })
      .def_property_readonly("goal_ranges", [](const Scene& s) {
        py::dict ranges;
        ranges["x"] = range_tuple(s.goal.x);
        ranges["y"] = range_tuple(s.goal.y);
        return ranges;
      })
      .def_property_readonly("nominal_start", [](const Scene& s) { return s.start.nominal().to_array(); })
      .def_property_readonly("nominal_goal", [](const Scene& s) { return std::array<double, 2>{s.goal.nominal().x, s.goal.nominal().y}; })
      .def_property_readonly("landing_half_widths", [](const Scene& s) { return py::make_tuple(s.landing.lx, s.landing.ly); })
      .def_property_readonly("bounds", [](const Scene& s) {
        return py::make_tuple(range_tuple(s.bounds.x), range_tuple(s.bounds.y), range_tuple(s.bounds.z));
      })
      .def_property_readonly("obstacles", &obstacle_array, "(count, 3) array: x, y, radius of each cylinder")
      .def("__repr__", [](const Scene& s) { return "<uavbench.Scene '" + s.name + "'>"; });

  module.def("load_scene", &load_scene_argument, py::arg("name_or_path"),
             "A built-in scene name (scene_names()) or a scene YAML file");
  module.def("parse_scene", &parse_scene_yaml, py::arg("yaml"), py::arg("origin") = "<python>", "A scene from YAML text; `origin` names it in errors");
  module.def("scene_names", &builtin_scene_names, "The built-in scenes");
}

}  // namespace uavbench::python
