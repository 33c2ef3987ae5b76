#pragma once

#include <algorithm>
#include <cmath>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

inline double clip_torque(const KinematicParams& k, double tau) {
  return std::clamp(tau, k.tau_min, k.tau_max);
}

// One explicit Euler step of equation (aa). The one step every part of the
// project uses: environment, planners' propagators and replay alike.
// `tau` must already be clipped (see clip_torque).
inline UavState step_kinematics(const KinematicParams& k, const UavState& s, double tau) {
  UavState next;
  next.x = s.x + k.v1 * std::cos(s.psi) * k.dt;
  next.y = s.y + k.v1 * std::sin(s.psi) * k.dt;
  next.z = s.z - k.v2 * k.dt;
  next.psi = s.psi + s.psi_dot * k.dt;
  next.psi_dot = s.psi_dot + tau * k.dt;
  return next;
}

}  // namespace uavbench
