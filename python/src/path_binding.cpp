// Paths in Python (uavbench._core.Path) and their replay: a path from any
// producer (a planner, a policy, a user's own learner) as NumPy arrays,
// re-scored by the replay every method goes through (docs/python.md,
// "Planners, replay and tracking").
#include "path_binding.hpp"

#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"

namespace py = pybind11;

namespace uavbench::python {

namespace {

py::array_t<double> column(const Path& path, double (*value)(const PathSample&)) {
  py::array_t<double> out(static_cast<py::ssize_t>(path.size()));
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < path.size(); ++i) data[i] = value(path.samples[i]);
  return out;
}

// One sample per row of `states` [N, 5], t = i dt, the torque applied from
// each (N - 1 values, or N with the last one ignored: nothing follows it).
Path path_from_arrays(const DoubleArray& states, const DoubleArray& torques, double dt) {
  if (states.ndim() != 2 || states.shape(1) != static_cast<py::ssize_t>(UavState::kSize)) {
    throw InputError("states: expected an array of shape (N, 5) (x, y, z, psi, psi_dot), got " + std::to_string(states.ndim()) +
                     " dimensions");
  }
  const py::ssize_t n = states.shape(0);
  if (n < 1) throw InputError("states: a path needs at least one state");
  if (torques.ndim() != 1 || (torques.shape(0) != n - 1 && torques.shape(0) != n)) {
    throw InputError("torques: expected " + std::to_string(n - 1) + " torques (one per transition) for " + std::to_string(n) +
                     " states, got " + std::to_string(torques.size()));
  }
  if (!(dt > 0.0)) throw InputError("dt: must be > 0");
  Path path;
  path.samples.resize(static_cast<std::size_t>(n));
  auto s = states.unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    PathSample& sample = path.samples[static_cast<std::size_t>(i)];
    sample.t = static_cast<double>(i) * dt;
    sample.state = {s(i, 0), s(i, 1), s(i, 2), s(i, 3), s(i, 4)};
    sample.tau = i + 1 < n ? torques.data()[i] : 0.0;
  }
  return path;
}

Path read_path_argument(const std::string& file) {
  require_existing(file, file + ": cannot read: No such file or directory");
  return read_path_csv(file);
}

// The CLI's replay record (plan/run.json "replay"): the path's torques
// flown from its first state, towards `goal` or the scene's nominal goal.
std::string replay_record(const Scene& scene, const Path& path, std::optional<std::array<double, 2>> goal) {
  if (path.empty()) throw InputError("path: has no samples");
  check_path_for_scene(path, scene, "path");
  const Goal towards = goal ? Goal{(*goal)[0], (*goal)[1]} : scene.goal.nominal();
  const Flight flight = fly(scene, path.samples.front().state, towards, path.torques());
  ReplayScore score;
  score.total_return = flight.total_return;
  score.landed = flight.success;
  score.collided = flight.collided;
  score.collision_steps = flight.collision_steps;
  score.steps = flight.steps;
  score.min_clearance = flight.min_clearance;
  score.max_state_difference = max_state_difference(path, flight.path);
  return nlohmann::json(score).dump();
}

}  // namespace

py::array_t<double> path_times(const Path& path) {
  return column(path, [](const PathSample& p) { return p.t; });
}

py::array_t<double> path_torques(const Path& path) {
  return column(path, [](const PathSample& p) { return p.tau; });
}

py::array_t<double> path_states(const Path& path) {
  py::array_t<double> out({static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(UavState::kSize)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto values = path.samples[i].state.to_array();
    for (std::size_t k = 0; k < values.size(); ++k) view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = values[k];
  }
  return out;
}

void bind_path(py::module_& module) {
  py::class_<Path>(module, "Path", "Time-stamped states and the torque applied from each (the project's currency)")
      .def_property_readonly("t", &path_times, "[N] times [s]")
      .def_property_readonly("states", &path_states, "[N, 5] x, y, z, psi, psi_dot")
      .def_property_readonly("tau", &path_torques, "[N] torque applied from each state (the last 0)")
      .def_property_readonly("torques", [](const Path& p) { return p.torques(); }, "The N - 1 torques of the transitions")
      .def("__len__", &Path::size)
      .def("csv", &path_csv, "path.csv's text (t,x,y,z,psi,psi_dot,tau; max_digits10 digits)")
      .def("save", [](const Path& p, const std::string& file) { write_path_csv(p, file); }, py::arg("file"),
           "Writes path.csv atomically")
      .def("__repr__", [](const Path& p) { return "<uavbench.Path of " + std::to_string(p.size()) + " samples>"; });
  module.def("path_from_arrays", &path_from_arrays, py::arg("states"), py::arg("torques"), py::arg("dt"));
  module.def("read_path", &read_path_argument, py::arg("file"), "A path.csv (or a rollout trajectory)");
  module.def("replay_record", &replay_record, py::arg("scene"), py::arg("path"), py::arg("goal") = py::none(),
             "JSON of the replay score (plan/run.json's \"replay\")");
}

}  // namespace uavbench::python
