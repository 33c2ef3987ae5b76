#pragma once

#include <array>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"
#include "uavbench/rl/binary_io.hpp"

namespace uavbench::rl {

// Fixed affine scaling of the observation [x, y, z, psi, psi_dot, gx, gy]
// to roughly [-1, 1], taken from the scene (bounds, start heading) so that
// it is known before any data and identical on every run of a scene: the
// replay buffer can hold normalised observations, HER can relabel them, and
// the checkpoint records the scaling a policy was trained with.
struct ObservationNormalizer {
  std::array<float, kObservationSize> offset{};
  std::array<float, kObservationSize> scale{};

  static ObservationNormalizer for_scene(const Scene& scene);
  // The identity, for agents on other tasks (tests).
  static ObservationNormalizer identity();

  // out[i] = (observation[i] - offset[i]) / scale[i]
  void apply(const Observation& observation, float* out) const;

  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);
  bool operator==(const ObservationNormalizer&) const = default;
};

// Agents act in [-1, 1]; the scene's torque is bias + scale * a.
struct ActionScaling {
  double scale = 0.5;
  double bias = 0.0;
  static ActionScaling for_scene(const Scene& scene);
  double torque(float action) const { return bias + scale * static_cast<double>(action); }
};

}  // namespace uavbench::rl
