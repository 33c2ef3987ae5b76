#pragma once

#include <Eigen/Core>

#include "uavbench/eval/tracking/hexarotor_params.hpp"

namespace uavbench::eval {

using RotorVector = Eigen::Matrix<double, 6, 1>;
using Wrench = Eigen::Matrix<double, 6, 1>;  // [f_B; tau_B] in the body frame
using AllocationMatrix = Eigen::Matrix<double, 6, 6>;

// Rotor geometry and the allocation matrix of the tilted hexarotor
// (docs/hexarotor.md, "Rotors and allocation"; Rajappa et al. 2015,
// "Modeling, control and design
// optimization for a fully-actuated hexarotor aerial vehicle with tilted
// propellers"):
//
//   gamma_i = (i-1) pi/3 - pi/6,  r_i = L [cos gamma_i, sin gamma_i, 0],
//   alpha_i = (-1)^i alpha,  beta_i = beta,  sigma_i = (-1)^(i-1),
//   e_i = Rz(gamma_i) Ry(beta_i) Rx(alpha_i) e3,
//   [f_B; tau_B] = A u,  A_{:,i} = [k e_i; k r_i × e_i + sigma_i b e_i],  u_i = omega_i².
//
// For alpha != 0 the matrix is invertible (the vehicle is fully actuated);
// for alpha = beta = 0 it has rank 4 and the inverse below is the
// Moore-Penrose pseudo-inverse, exact for every wrench with zero lateral
// force, which is all that the cascade controller asks for.
class RotorAllocation {
 public:
  explicit RotorAllocation(const HexarotorParams& params);

  const AllocationMatrix& matrix() const { return allocation_; }
  const AllocationMatrix& inverse() const { return inverse_; }

  // Body wrench of the rotors spinning at `omega`: A omega².
  Wrench wrench(const RotorVector& omega) const;

  // u = A⁻¹ w, then omega_i = clamp(sqrt(max(u_i, 0)), omega_min, omega_max).
  // Returns true when any rotor had to be clamped (a saturated request).
  bool rotor_speeds_for(const Wrench& wrench, RotorVector* omega) const;

  // Thrust axis and position of rotor i (0-based), in the body frame.
  const Eigen::Vector3d& thrust_axis(int i) const { return axes_[i]; }
  const Eigen::Vector3d& rotor_position(int i) const { return positions_[i]; }

 private:
  double omega_min_;
  double omega_max_;
  Eigen::Vector3d axes_[6];
  Eigen::Vector3d positions_[6];
  AllocationMatrix allocation_;
  AllocationMatrix inverse_;
};

}  // namespace uavbench::eval
