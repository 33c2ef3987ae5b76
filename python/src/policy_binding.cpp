// Trained policies in Python: uavbench._core.Policy, a train directory's
// policy.bin (or best.bin) acting as `uavbench eval` flies it, bit for bit
// (rl/training/policy_rollout.cpp: normalise [s, g], the deterministic action, the
// scene's torque scaling). The one file of the module that knows rl/.
#include <filesystem>
#include <string>

#include <pybind11/numpy.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/rl/training/checkpoint.hpp"

namespace py = pybind11;

namespace uavbench::python {

namespace {

class Policy {
 public:
  Policy(const std::string& directory, const std::string& checkpoint) {
    if (checkpoint != "policy" && checkpoint != "best") {
      throw InputError("checkpoint='" + checkpoint + "': expected 'policy' (final) or 'best'");
    }
    file_ = (std::filesystem::path(directory) / (checkpoint + ".bin")).string();
    require_existing(file_, directory + ": no " + checkpoint + ".bin there (train with `uavbench train --out DIR`)");
    policy_ = rl::load_policy_file(file_);
    rl::check_uav_policy(policy_, file_);
  }

  // The torque for each observation [x, y, z, psi, psi_dot, gx, gy].
  void act(const double* observations, std::size_t count, double* torques) {
    float inputs[rl::ObservationNormalizer::kMaxSize];
    for (std::size_t i = 0; i < count; ++i) {
      Observation observation;
      for (std::size_t k = 0; k < observation.size(); ++k) observation[k] = observations[i * observation.size() + k];
      policy_.info.normalizer.apply(observation, inputs);
      float action = 0.0f;
      policy_.agent->act(inputs, /*deterministic=*/true, &action);
      torques[i] = policy_.info.action_scaling.torque(action);
    }
  }

  const std::string& file() const { return file_; }
  const rl::PolicyInfo& info() const { return policy_.info; }

 private:
  std::string file_;
  rl::LoadedPolicy policy_;
};

// One observation [7] gives a float, a batch [N, 7] an array [N].
py::object act(Policy& policy, const DoubleArray& observations) {
  const auto width = static_cast<py::ssize_t>(kObservationSize);
  const bool single = observations.ndim() == 1;
  if (!(single && observations.shape(0) == width) && !(observations.ndim() == 2 && observations.shape(1) == width)) {
    throw InputError("observation: expected shape (7,) or (N, 7) ([x, y, z, psi, psi_dot, gx, gy]), got " +
                     std::to_string(observations.ndim()) + " dimensions of " + std::to_string(observations.size()) + " values");
  }
  const py::ssize_t count = single ? 1 : observations.shape(0);
  py::array_t<double> torques(count);
  policy.act(observations.data(), static_cast<std::size_t>(count), torques.mutable_data());
  if (single) return py::float_(torques.at(0));
  return torques;
}

}  // namespace

void bind_policy(py::module_& module) {
  py::class_<Policy>(module, "Policy", "A trained policy (a train directory's policy.bin or best.bin)")
      .def(py::init<const std::string&, const std::string&>(), py::arg("directory"), py::arg("checkpoint") = "policy")
      .def("act", &act, py::arg("observation"), "The deterministic torque: one observation [7] or a batch [N, 7]")
      .def_property_readonly("file", &Policy::file)
      .def_property_readonly("agent", [](const Policy& p) { return p.info().agent_name; })
      .def_property_readonly("episode", [](const Policy& p) { return p.info().episode; }, "Training episodes behind it")
      .def("__repr__", [](const Policy& p) { return "<uavbench.Policy " + p.info().agent_name + " from " + p.file() + ">"; });
}

}  // namespace uavbench::python
