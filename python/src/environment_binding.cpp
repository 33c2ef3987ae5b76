// uavbench._core.EnvironmentBatch: N UAV environments stepped by one call
// on NumPy arrays, with the GIL released (environment_batch.hpp). The
// Python classes of uavbench.make and uavbench.make_vector hold one.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "environment_batch.hpp"
#include "uavbench/core/error.hpp"

namespace py = pybind11;

namespace uavbench::python {

namespace {

// `array` holds `rows` x `columns` values, whatever its shape.
void check_size(const DoubleArray& array, py::ssize_t rows, py::ssize_t columns, const std::string& name) {
  if (array.size() != rows * columns) {
    throw InputError(name + ": expected " + std::to_string(rows * columns) + " values (" + std::to_string(rows) + " x " +
                     std::to_string(columns) + "), got " + std::to_string(array.size()));
  }
}

py::array_t<double> observation_rows(const EnvironmentBatch& batch) {
  return py::array_t<double>({static_cast<py::ssize_t>(batch.size()), py::ssize_t{kObservationValues}});
}

py::dict step(EnvironmentBatch& batch, const DoubleArray& torques) {
  const auto n = static_cast<py::ssize_t>(batch.size());
  check_size(torques, n, 1, "action");
  py::array_t<double> observations = observation_rows(batch), final_observations = observation_rows(batch);
  py::array_t<double> rewards(n), start_rewards(n);
  py::array_t<bool> terminated(n), truncated(n), success(n), collision(n);
  py::array_t<std::uint64_t> seeds(n);
  BatchStepOutput out;
  out.observations = observations.mutable_data();
  out.rewards = rewards.mutable_data();
  out.terminated = terminated.mutable_data();
  out.truncated = truncated.mutable_data();
  out.success = success.mutable_data();
  out.collision = collision.mutable_data();
  out.final_observations = final_observations.mutable_data();
  out.start_rewards = start_rewards.mutable_data();
  out.seeds = seeds.mutable_data();
  const double* in = torques.data();
  {
    py::gil_scoped_release released;
    batch.step(in, out);
  }
  py::dict result;
  result["observation"] = observations;
  result["reward"] = rewards;
  result["terminated"] = terminated;
  result["truncated"] = truncated;
  result["success"] = success;
  result["collision"] = collision;
  result["final_observation"] = final_observations;
  result["start_reward"] = start_rewards;
  result["seed"] = seeds;
  return result;
}

py::tuple reset_all(EnvironmentBatch& batch, std::uint64_t seed) {
  py::array_t<double> observations = observation_rows(batch);
  py::array_t<double> start_rewards(static_cast<py::ssize_t>(batch.size()));
  batch.reset_all(seed, observations.mutable_data(), start_rewards.mutable_data());
  return py::make_tuple(observations, start_rewards);
}

void check_index(const EnvironmentBatch& batch, int index) {
  if (index < 0 || index >= batch.size()) {
    throw InputError("environment index " + std::to_string(index) + ": out of range [0, " + std::to_string(batch.size()) + ")");
  }
}

py::tuple reset_one(EnvironmentBatch& batch, int index, std::uint64_t seed) {
  check_index(batch, index);
  py::array_t<double> observation(kObservationValues);
  double start_reward = 0.0;
  batch.reset_one(index, seed, observation.mutable_data(), &start_reward);
  return py::make_tuple(observation, start_reward);
}

py::tuple reset_one_to(EnvironmentBatch& batch, int index, const DoubleArray& start, const DoubleArray& goal) {
  check_index(batch, index);
  check_size(start, 1, kStateSize, "options['start'] (x, y, z, psi, psi_dot)");
  check_size(goal, 1, kGoalSize, "options['goal'] (x, y)");
  py::array_t<double> observation(kObservationValues);
  double start_reward = 0.0;
  batch.reset_one_to(index, state_from(start.data()), Goal{goal.data()[0], goal.data()[1]}, observation.mutable_data(),
                     &start_reward);
  return py::make_tuple(observation, start_reward);
}

// Rows of desired goals and reached states, as GoalEnv's compute_reward
// gets them (one row, or a batch).
py::ssize_t goal_rows(const DoubleArray& desired, const DoubleArray& states) {
  const py::ssize_t rows = desired.size() / kGoalSize;
  check_size(desired, rows, kGoalSize, "desired_goal");
  check_size(states, rows, kStateSize, "info['state'] (one reached state per desired goal)");
  return rows;
}

py::array_t<double> compute_rewards(const EnvironmentBatch& batch, const DoubleArray& desired, const DoubleArray& states) {
  const py::ssize_t rows = goal_rows(desired, states);
  py::array_t<double> rewards(rows);
  batch.compute_rewards(static_cast<int>(rows), desired.data(), states.data(), rewards.mutable_data());
  return rewards;
}

py::array_t<bool> compute_terminated(const EnvironmentBatch& batch, const DoubleArray& desired, const DoubleArray& states) {
  const py::ssize_t rows = goal_rows(desired, states);
  py::array_t<bool> terminated(rows);
  batch.compute_terminated(static_cast<int>(rows), desired.data(), states.data(), terminated.mutable_data());
  return terminated;
}

}  // namespace

void bind_environment(py::module_& module) {
  py::class_<EnvironmentBatch>(module, "EnvironmentBatch",
                               "N UAV environments stepped together (the Python classes' engine; docs/python.md)")
      .def(py::init<const Scene&, int, int, bool>(), py::arg("scene"), py::arg("count"), py::arg("max_episode_steps"),
           py::arg("auto_reset"))
      .def_property_readonly("size", &EnvironmentBatch::size)
      .def_property_readonly("scene", &EnvironmentBatch::scene, py::return_value_policy::copy)
      .def("reset_all", &reset_all, py::arg("seed"), "(observations [N, 7], start rewards [N]); copy i gets seed + i")
      .def("reset_one", &reset_one, py::arg("index"), py::arg("seed"))
      .def("reset_one_to", &reset_one_to, py::arg("index"), py::arg("start"), py::arg("goal"))
      .def("step", &step, py::arg("torques"), "One step of every copy; a dict of arrays")
      .def("episode_seed", &EnvironmentBatch::episode_seed, py::arg("index"))
      .def("compute_rewards", &compute_rewards, py::arg("desired_goals"), py::arg("states"))
      .def("compute_terminated", &compute_terminated, py::arg("desired_goals"), py::arg("states"));
}

}  // namespace uavbench::python
