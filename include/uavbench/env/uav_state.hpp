#pragma once

#include <array>
#include <cstddef>

namespace uavbench {

// Kinematic UAV state of the paper (Section III): position, yaw, yaw rate.
struct UavState {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double psi = 0.0;      // yaw angle [rad]
  double psi_dot = 0.0;  // yaw rate [rad/s]

  static constexpr std::size_t kSize = 5;
  std::array<double, kSize> to_array() const { return {x, y, z, psi, psi_dot}; }
  bool operator==(const UavState&) const = default;
};

// Centre of the landing square on the xy-plane.
struct Goal {
  double x = 0.0;
  double y = 0.0;

  static constexpr std::size_t kSize = 2;
  bool operator==(const Goal&) const = default;
};

// Observation seen by agents: the state with the goal merged in, as the
// paper does, so that a goal-conditioned policy is a plain policy.
inline constexpr std::size_t kObservationSize = UavState::kSize + Goal::kSize;
using Observation = std::array<double, kObservationSize>;

inline Observation make_observation(const UavState& s, const Goal& g) {
  return {s.x, s.y, s.z, s.psi, s.psi_dot, g.x, g.y};
}

// The action is one number: the yaw torque tau.
inline constexpr std::size_t kActionSize = 1;

}  // namespace uavbench
