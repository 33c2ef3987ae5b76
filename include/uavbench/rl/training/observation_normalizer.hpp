#pragma once

#include <array>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"
#include "uavbench/rl/nn/binary_io.hpp"

namespace uavbench::rl {

// Fixed affine scaling of the observation [x, y, z, psi, psi_dot, gx, gy]
// to roughly [-1, 1], taken from the scene (bounds, start heading) so that
// it is known before any data and identical on every run of a scene: the
// replay buffer can hold normalised observations, HER can relabel them, and
// the checkpoint records the scaling a policy was trained with.
//
// Goal features (ours, off by default; docs/learners.md, "Goal features"):
// with goal_feature_scale s > 0 two inputs follow the seven,
//   tanh((x - gx) / s), tanh((y - gy) / s),
// the position relative to the goal at a resolution the landing square's
// edge needs. Scaled by the bounds, 5 cm is 0.003 of an input's range: a
// path 5 cm beside the square and one through its corner look alike to the
// networks, and HER's goals near the true one (which the near miss does
// reach) teach that the miss lands. With s = 0.5 m, 5 cm is 0.1.
struct ObservationNormalizer {
  std::array<float, kObservationSize> offset{};
  std::array<float, kObservationSize> scale{};
  float goal_feature_scale = 0.0f;  // s [m]; 0: the paper's seven inputs

  static ObservationNormalizer for_scene(const Scene& scene, double goal_feature_scale = 0.0);
  // The identity, for agents on other tasks (tests).
  static ObservationNormalizer identity();

  // Inputs written by apply: kObservationSize, or + kGoalFeatures.
  int size() const { return size_for(goal_feature_scale); }
  static int size_for(double goal_feature_scale) {
    return static_cast<int>(kObservationSize) + (goal_feature_scale > 0.0 ? kGoalFeatures : 0);
  }
  static constexpr int kGoalFeatures = 2;
  static constexpr int kMaxSize = static_cast<int>(kObservationSize) + kGoalFeatures;

  // out[i] = (observation[i] - offset[i]) / scale[i], then the goal features;
  // `out` holds size() floats.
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
