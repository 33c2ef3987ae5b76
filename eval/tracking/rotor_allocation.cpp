#include "uavbench/eval/tracking/rotor_allocation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace uavbench::eval {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

RotorAllocation::RotorAllocation(const HexarotorParams& p) : omega_min_(p.omega_min), omega_max_(p.omega_max) {
  for (int i = 0; i < 6; ++i) {
    const int n = i + 1;  // rotors 1..6 (docs/hexarotor.md, "Rotors and allocation")
    const double gamma = (n - 1) * kPi / 3.0 - kPi / 6.0;
    const double alpha = (n % 2 == 0 ? 1.0 : -1.0) * p.tilt_alpha;  // (-1)^n alpha
    const double beta = p.tilt_beta;
    const double sigma = (n % 2 == 1) ? 1.0 : -1.0;  // (-1)^(n-1)
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    const double cb = std::cos(beta), sb = std::sin(beta);
    const double cg = std::cos(gamma), sg = std::sin(gamma);
    // e_i = Rz(gamma) Ry(beta) Rx(alpha) e3, expanded.
    axes_[i] = Eigen::Vector3d(ca * sb * cg + sa * sg, ca * sb * sg - sa * cg, ca * cb);
    positions_[i] = p.arm_length * Eigen::Vector3d(cg, sg, 0.0);
    allocation_.col(i).head<3>() = p.thrust_coefficient * axes_[i];
    allocation_.col(i).tail<3>() =
        p.thrust_coefficient * positions_[i].cross(axes_[i]) + sigma * p.drag_coefficient * axes_[i];
  }
  // The pseudo-inverse V S⁺ Uᵀ is the inverse when A has full rank
  // (alpha != 0) and the least-squares, minimum-norm solution otherwise
  // (alpha = beta = 0, rank 4). Singular values below 1e-9 of the largest
  // count as zero: A's entries are ~1e-5 and its conditioning ~1e2.
  const Eigen::JacobiSVD<AllocationMatrix> svd(allocation_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix<double, 6, 1>& s = svd.singularValues();
  Eigen::Matrix<double, 6, 1> s_plus;
  for (int i = 0; i < 6; ++i) s_plus[i] = s[i] > 1e-9 * s[0] ? 1.0 / s[i] : 0.0;
  inverse_ = svd.matrixV() * s_plus.asDiagonal() * svd.matrixU().transpose();
}

Wrench RotorAllocation::wrench(const RotorVector& omega) const {
  return allocation_ * omega.cwiseProduct(omega);
}

bool RotorAllocation::rotor_speeds_for(const Wrench& wrench, RotorVector* omega) const {
  const RotorVector u = inverse_ * wrench;
  bool saturated = false;
  for (int i = 0; i < 6; ++i) {
    const double speed = std::sqrt(std::max(u[i], 0.0));
    // A rotor cannot push backwards (u < 0) nor spin past its limits.
    if (u[i] < omega_min_ * omega_min_ || speed > omega_max_) saturated = true;
    (*omega)[i] = std::clamp(speed, omega_min_, omega_max_);
  }
  return saturated;
}

}  // namespace uavbench::eval
