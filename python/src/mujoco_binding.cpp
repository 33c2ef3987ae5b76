// The MuJoCo locomotion tasks in Python (mujoco/, docs/mujoco.md):
// uavbench._core.LocomotionEnvironment, what uavbench.make("mujoco:TASK")
// steps. Observations and actions are the task's own (actions in [-1, 1]).
#include <memory>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/mujoco/mujoco_environment.hpp"

namespace py = pybind11;

namespace uavbench::python {

namespace {

// MujocoEnvironment with the order of calls checked here, so that a
// misordered call is a ValueError instead of its logic_error.
class LocomotionEnvironment {
 public:
  LocomotionEnvironment(const std::string& task, int max_episode_steps)
      : environment_(std::make_unique<mujoco::MujocoEnvironment>(mujoco::find_locomotion_task(task), max_episode_steps)) {}

  py::array_t<double> reset(std::uint64_t seed) {
    py::array_t<double> observation(environment_->observation_size());
    environment_->reset(seed, observation.mutable_data());
    running_ = true;
    return observation;
  }

  py::tuple step(const DoubleArray& action) {
    if (!running_) throw InputError("step() before reset() or after the episode ended: call reset() first");
    if (action.size() != environment_->action_size()) {
      throw InputError("action: expected " + std::to_string(environment_->action_size()) + " values, got " +
                       std::to_string(action.size()));
    }
    py::array_t<double> observation(environment_->observation_size());
    const mujoco::LocomotionStep step = environment_->step(action.data(), observation.mutable_data());
    running_ = !step.terminated && !step.truncated;
    return py::make_tuple(observation, step.reward, step.terminated, step.truncated, step.forward_velocity);
  }

  int observation_size() const { return environment_->observation_size(); }
  int action_size() const { return environment_->action_size(); }
  int max_episode_steps() const { return environment_->max_episode_steps(); }

 private:
  std::unique_ptr<mujoco::MujocoEnvironment> environment_;
  bool running_ = false;
};

}  // namespace

void bind_mujoco(py::module_& module) {
  module.attr("have_mujoco") = true;
  module.def("locomotion_task_names", &mujoco::locomotion_task_names);
  py::class_<LocomotionEnvironment>(module, "LocomotionEnvironment", "A MuJoCo locomotion task (docs/mujoco.md)")
      .def(py::init<const std::string&, int>(), py::arg("task"), py::arg("max_episode_steps"))
      .def("reset", &LocomotionEnvironment::reset, py::arg("seed"))
      .def("step", &LocomotionEnvironment::step, py::arg("action"),
           "(observation, reward, terminated, truncated, forward velocity)")
      .def_property_readonly("observation_size", &LocomotionEnvironment::observation_size)
      .def_property_readonly("action_size", &LocomotionEnvironment::action_size)
      .def_property_readonly("max_episode_steps", &LocomotionEnvironment::max_episode_steps);
}

}  // namespace uavbench::python
