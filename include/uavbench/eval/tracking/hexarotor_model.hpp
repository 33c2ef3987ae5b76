#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "uavbench/eval/tracking/hexarotor_params.hpp"
#include "uavbench/eval/tracking/rotor_allocation.hpp"

namespace uavbench::eval {

// Full state of the simulated hexarotor: rigid body plus the six rotors.
struct HexarotorState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // p, world frame, z up [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();    // v = p', world frame [m/s]
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // R: body -> world
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();  // w, body frame [rad/s]
  RotorVector rotor_speeds = RotorVector::Zero();        // omega_i [rad/s]

  Eigen::Matrix3d rotation() const { return attitude.toRotationMatrix(); }
};

// ZYX Euler angles (phi, theta, psi) = (roll, pitch, yaw) of R = Rz(psi) Ry(theta) Rx(phi).
Eigen::Vector3d euler_angles(const Eigen::Matrix3d& rotation);
Eigen::Quaterniond attitude_from_euler(const Eigen::Vector3d& roll_pitch_yaw);

// Time derivative of a HexarotorState, in the same layout.
struct HexarotorStateDerivative {
  Eigen::Vector3d position;
  Eigen::Vector3d velocity;
  Eigen::Vector4d attitude;  // quaternion derivative (w, x, y, z)
  Eigen::Vector3d body_rates;
  RotorVector rotor_speeds;
};

// The tilted hexarotor of docs/hexarotor.md ("Rigid body and frames",
// "Rotors and allocation"): Newton-Euler rigid body driven by six lagged
// rotors,
//
//   m p'' = -m g e3 + R f_B,   J w' = -w × J w + tau_B,   R' = R [w]×,
//   [f_B; tau_B] = A omega²,   omega' = (omega_cmd - omega) / T_m,
//
// with omega_cmd already clamped to [omega_min, omega_max] by the
// controller's allocation. The attitude is integrated as a unit quaternion,
// q' = ½ q ⊗ (0, w), which is R' = R [w]× without drift off SO(3) once the
// quaternion is renormalised after each step. Integration: classical RK4,
// at 1 kHz in the tracker (our choice, docs/hexarotor.md, "Simulation and
// control rates").
class HexarotorModel {
 public:
  explicit HexarotorModel(const HexarotorParams& params);

  const HexarotorParams& params() const { return params_; }
  const RotorAllocation& allocation() const { return allocation_; }

  // State derivative with the rotors' wrench and the commanded speeds held.
  void derivative(const HexarotorState& x, const RotorVector& omega_cmd, HexarotorStateDerivative* dx) const;

  // One RK4 step of length dt with omega_cmd held (zero-order hold).
  void step(const RotorVector& omega_cmd, double dt, HexarotorState* x) const;

  // One RK4 step of the rigid body alone under a body wrench held over the
  // step, rotors left as they are. For checks of the rigid-body equations
  // (free fall, pure torques) independent of the allocation.
  void step_rigid_body(const Wrench& body_wrench, double dt, HexarotorState* x) const;

  // Kinetic energy ½ m |v|² + ½ wᵀ J w, potential m g z, and the angular
  // momentum R J w in the world frame: the invariants the tests check.
  double kinetic_energy(const HexarotorState& x) const;
  double potential_energy(const HexarotorState& x) const;
  Eigen::Vector3d angular_momentum_world(const HexarotorState& x) const;

  // Rotor speed that holds the vehicle level in hover (all six equal).
  double hover_rotor_speed() const;

 private:
  template <typename Derivative>
  void rk4(const Derivative& f, double dt, HexarotorState* x) const;
  void rigid_body_derivative(const HexarotorState& x, const Wrench& body_wrench, HexarotorStateDerivative* dx) const;

  HexarotorParams params_;
  RotorAllocation allocation_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inertia_inverse_;
};

}  // namespace uavbench::eval
