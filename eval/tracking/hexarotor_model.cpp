#include "uavbench/eval/tracking/hexarotor_model.hpp"

#include <algorithm>
#include <cmath>

namespace uavbench::eval {

Eigen::Vector3d euler_angles(const Eigen::Matrix3d& r) {
  // R = Rz(psi) Ry(theta) Rx(phi): R(2,0) = -sin(theta).
  const double sin_pitch = std::clamp(-r(2, 0), -1.0, 1.0);
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(sin_pitch), std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Quaterniond attitude_from_euler(const Eigen::Vector3d& e) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitX()));
}

HexarotorModel::HexarotorModel(const HexarotorParams& params)
    : params_(params), allocation_(params), inertia_(params.inertia()),
      inertia_inverse_(params.inertia_diagonal.cwiseInverse().asDiagonal()) {}

void HexarotorModel::rigid_body_derivative(const HexarotorState& x, const Wrench& w, HexarotorStateDerivative* dx) const {
  const Eigen::Matrix3d r = x.rotation();
  const Eigen::Vector3d& omega = x.body_rates;
  dx->position = x.velocity;
  // m p'' = -m g e3 + R f_B
  dx->velocity = r * w.head<3>() / params_.mass - params_.gravity * Eigen::Vector3d::UnitZ();
  // q' = ½ q ⊗ (0, w), i.e. R' = R [w]×
  const Eigen::Quaterniond q_dot = x.attitude * Eigen::Quaterniond(0.0, omega.x(), omega.y(), omega.z());
  dx->attitude = 0.5 * Eigen::Vector4d(q_dot.w(), q_dot.x(), q_dot.y(), q_dot.z());
  // J w' = -w × J w + tau_B
  dx->body_rates = inertia_inverse_ * (w.tail<3>() - omega.cross(inertia_ * omega));
  dx->rotor_speeds.setZero();
}

void HexarotorModel::derivative(const HexarotorState& x, const RotorVector& omega_cmd, HexarotorStateDerivative* dx) const {
  rigid_body_derivative(x, allocation_.wrench(x.rotor_speeds), dx);
  // First-order motor lag; T_m = 0 is handled in step() as an ideal motor.
  if (params_.motor_time_constant > 0.0) {
    dx->rotor_speeds = (omega_cmd - x.rotor_speeds) / params_.motor_time_constant;
  }
}

namespace {

HexarotorState advanced(const HexarotorState& x, const HexarotorStateDerivative& d, double h) {
  HexarotorState y;
  y.position = x.position + h * d.position;
  y.velocity = x.velocity + h * d.velocity;
  y.attitude = Eigen::Quaterniond(x.attitude.w() + h * d.attitude[0], x.attitude.x() + h * d.attitude[1],
                                  x.attitude.y() + h * d.attitude[2], x.attitude.z() + h * d.attitude[3]);
  y.body_rates = x.body_rates + h * d.body_rates;
  y.rotor_speeds = x.rotor_speeds + h * d.rotor_speeds;
  return y;
}

}  // namespace

template <typename Derivative>
void HexarotorModel::rk4(const Derivative& f, double dt, HexarotorState* x) const {
  HexarotorStateDerivative k1, k2, k3, k4;
  f(*x, &k1);
  f(advanced(*x, k1, 0.5 * dt), &k2);
  f(advanced(*x, k2, 0.5 * dt), &k3);
  f(advanced(*x, k3, dt), &k4);
  HexarotorStateDerivative sum;
  sum.position = k1.position + 2.0 * (k2.position + k3.position) + k4.position;
  sum.velocity = k1.velocity + 2.0 * (k2.velocity + k3.velocity) + k4.velocity;
  sum.attitude = k1.attitude + 2.0 * (k2.attitude + k3.attitude) + k4.attitude;
  sum.body_rates = k1.body_rates + 2.0 * (k2.body_rates + k3.body_rates) + k4.body_rates;
  sum.rotor_speeds = k1.rotor_speeds + 2.0 * (k2.rotor_speeds + k3.rotor_speeds) + k4.rotor_speeds;
  *x = advanced(*x, sum, dt / 6.0);
  x->attitude.normalize();  // back onto the unit sphere (SO(3))
}

void HexarotorModel::step(const RotorVector& omega_cmd, double dt, HexarotorState* x) const {
  if (params_.motor_time_constant <= 0.0) x->rotor_speeds = omega_cmd;  // ideal motors
  rk4([&](const HexarotorState& s, HexarotorStateDerivative* d) { derivative(s, omega_cmd, d); }, dt, x);
}

void HexarotorModel::step_rigid_body(const Wrench& body_wrench, double dt, HexarotorState* x) const {
  rk4([&](const HexarotorState& s, HexarotorStateDerivative* d) { rigid_body_derivative(s, body_wrench, d); }, dt, x);
}

double HexarotorModel::kinetic_energy(const HexarotorState& x) const {
  return 0.5 * params_.mass * x.velocity.squaredNorm() + 0.5 * x.body_rates.dot(inertia_ * x.body_rates);
}

double HexarotorModel::potential_energy(const HexarotorState& x) const {
  return params_.mass * params_.gravity * x.position.z();
}

Eigen::Vector3d HexarotorModel::angular_momentum_world(const HexarotorState& x) const {
  return x.rotation() * (inertia_ * x.body_rates);
}

double HexarotorModel::hover_rotor_speed() const {
  // Equal speeds cancel every lateral force and moment (alternating tilt
  // and spin), so hover needs sum_i A(2, i) u = m g.
  const double lift_per_u = allocation_.matrix().row(2).sum();
  return std::sqrt(params_.mass * params_.gravity / lift_per_u);
}

}  // namespace uavbench::eval
