#include "uavbench/eval/tracking/backstepping_controller.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "uavbench/eval/tracking/path_reference.hpp"
#include "uavbench/eval/tracking/second_order_jet.hpp"

namespace uavbench::eval {

std::string to_string(ControlMode mode) {
  return mode == ControlMode::kCascade ? "cascade" : "fully_actuated";
}

bool parse_control_mode(const std::string& text, ControlMode* mode) {
  if (text == "cascade") {
    *mode = ControlMode::kCascade;
  } else if (text == "fully_actuated") {
    *mode = ControlMode::kFullyActuated;
  } else {
    return false;
  }
  return true;
}

Eigen::Matrix3d euler_rate_matrix(const Eigen::Vector3d& eta) {
  const double sf = std::sin(eta[0]), cf = std::cos(eta[0]);
  const double st = std::sin(eta[1]), ct = std::cos(eta[1]);
  Eigen::Matrix3d w;
  w << 1.0, 0.0, -st,
       0.0, cf, sf * ct,
       0.0, -sf, cf * ct;
  return w;
}

Eigen::Matrix3d euler_rate_matrix_derivative(const Eigen::Vector3d& eta, const Eigen::Vector3d& rate) {
  const double sf = std::sin(eta[0]), cf = std::cos(eta[0]);
  const double st = std::sin(eta[1]), ct = std::cos(eta[1]);
  const double df = rate[0], dt = rate[1];
  Eigen::Matrix3d w;
  w << 0.0, 0.0, -ct * dt,
       0.0, -sf * df, cf * ct * df - sf * st * dt,
       0.0, -cf * df, -sf * ct * df - cf * st * dt;
  return w;
}

BacksteppingController::BacksteppingController(const HexarotorParams& params, const ControllerGains& gains,
                                               ControlMode mode)
    : params_(params), gains_(gains), mode_(mode), allocation_(params), inertia_(params.inertia()) {}

void BacksteppingController::reset() { chi_.setZero(); }

BacksteppingController::Attitude BacksteppingController::attitude_for_force(
    const Eigen::Vector3d& f, const Eigen::Vector3d& f1, const Eigen::Vector3d& f2, double yaw, double yaw_rate,
    double yaw_acceleration) const {
  Attitude out;
  SecondOrderJet fx{f.x(), f1.x(), f2.x()}, fy{f.y(), f1.y(), f2.y()}, fz{f.z(), f1.z(), f2.z()};
  // Keep a vertical component (a request to fall faster than g cannot be
  // met by tilting) and the tilt below max_tilt, scaling the horizontal
  // part. The scale is held constant in the jets: the feed-forward of a
  // capped attitude is only approximate, which is what tilt_limited reports.
  const double min_vertical = 0.1 * params_.gravity;
  if (fz.value < min_vertical) {
    fz = SecondOrderJet::constant(min_vertical);
    out.tilt_limited = true;
  }
  const double horizontal = std::hypot(fx.value, fy.value);
  const double max_horizontal = fz.value * std::tan(gains_.max_tilt);
  if (horizontal > max_horizontal) {
    const double scale = max_horizontal / horizontal;
    fx = scale * fx;
    fy = scale * fy;
    out.tilt_limited = true;
  }
  const SecondOrderJet psi{yaw, yaw_rate, yaw_acceleration};
  const SecondOrderJet s = sin(psi), c = cos(psi);
  const SecondOrderJet thrust = sqrt(fx * fx + fy * fy + fz * fz);
  // R e3 = f / |f| with R = Rz(psi) Ry(theta) Rx(phi) (docs/hexarotor.md,
  // "Rigid body and frames"):
  // phi_d = asin((fx s - fy c) / T), theta_d = atan2(fx c + fy s, fz).
  const SecondOrderJet roll = asin((fx * s - fy * c) / thrust);
  const SecondOrderJet pitch = atan2(fx * c + fy * s, fz);
  out.angle = {roll.value, pitch.value, yaw};
  out.rate = {roll.first, pitch.first, yaw_rate};
  out.acceleration = {roll.second, pitch.second, yaw_acceleration};
  out.thrust = thrust.value;
  return out;
}

void BacksteppingController::compute(const ReferencePoint& ref, const HexarotorState& state, double dt,
                                     ControlOutput* out) {
  const double c1 = gains_.c1, c2 = gains_.c2, lambda = gains_.lambda;
  const Eigen::Matrix3d r = state.rotation();
  const Eigen::Vector3d eta = euler_angles(r);
  const Eigen::Vector3d& w = state.body_rates;
  const Eigen::Matrix3d w_matrix = euler_rate_matrix(eta);
  const Eigen::Vector3d eta_rate = w_matrix.partialPivLu().solve(w);

  // Position: integral backstepping.
  const Eigen::Vector3d e1 = ref.position - state.position;
  const Eigen::Vector3d e2 = ref.velocity + c1 * e1 + lambda * chi_ - state.velocity;
  const double k_e1 = 1.0 - c1 * c1 + lambda, k_e2 = c1 + c2, k_chi = -c1 * lambda;
  const Eigen::Vector3d a_c = ref.acceleration + k_e1 * e1 + k_e2 * e2 + k_chi * chi_;
  out->position_error = e1;
  out->velocity_error = e2;
  out->position_lyapunov = 0.5 * e1.squaredNorm() + 0.5 * lambda * chi_.squaredNorm() + 0.5 * e2.squaredNorm();

  // a_c' and a_c'' for the desired attitude's rate and acceleration. a_c' is
  // exact along the actual motion: e1' = p_d' - v, e2' = p_d'' + c1 e1' +
  // lambda e1 - a, with the acceleration a = R f_B / m - g e3 computed from
  // the measured attitude and rotor speeds. a_c'' would need the vehicle's
  // jerk; it uses a' = a_c' instead (the attitude loop keeps up).
  const Eigen::Vector3d acceleration =
      r * allocation_.wrench(state.rotor_speeds).head<3>() / params_.mass - params_.gravity * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d e1_rate = ref.velocity - state.velocity;
  const Eigen::Vector3d e1_acceleration = ref.acceleration - acceleration;
  const Eigen::Vector3d e2_rate = ref.acceleration + c1 * e1_rate + lambda * e1 - acceleration;
  const Eigen::Vector3d a_c_rate = ref.jerk + k_e1 * e1_rate + k_e2 * e2_rate + k_chi * e1;
  const Eigen::Vector3d e2_acceleration = ref.jerk + c1 * e1_acceleration + lambda * e1_rate - a_c_rate;
  const Eigen::Vector3d a_c_acceleration = ref.snap + k_e1 * e1_acceleration + k_e2 * e2_acceleration + k_chi * e1_rate;

  // Desired force per unit mass, f_W / m = a_c + g e3.
  const Eigen::Vector3d force = a_c + params_.gravity * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d eta_d, eta_d_rate, eta_d_acceleration;
  Eigen::Vector3d body_force;
  out->tilt_limited = false;
  if (mode_ == ControlMode::kCascade) {
    const Attitude a = attitude_for_force(force, a_c_rate, a_c_acceleration, ref.yaw, ref.yaw_rate, ref.yaw_acceleration);
    eta_d = a.angle;
    eta_d_rate = a.rate;
    eta_d_acceleration = a.acceleration;
    body_force = Eigen::Vector3d(0.0, 0.0, params_.mass * a.thrust);
    out->tilt_limited = a.tilt_limited;
  } else {
    eta_d = Eigen::Vector3d(0.0, 0.0, ref.yaw);
    eta_d_rate = Eigen::Vector3d(0.0, 0.0, ref.yaw_rate);
    eta_d_acceleration = Eigen::Vector3d(0.0, 0.0, ref.yaw_acceleration);
    body_force = r.transpose() * (params_.mass * force);
  }
  out->desired_euler = eta_d;

  // Attitude: two-step backstepping on eta, exact through W(eta).
  const Eigen::Vector3d& k3 = gains_.attitude_k3;
  const Eigen::Vector3d& k4 = gains_.attitude_k4;
  Eigen::Vector3d e3 = eta_d - eta;
  for (int i = 0; i < 3; ++i) e3[i] = wrap_angle(e3[i]);
  const Eigen::Vector3d e4 = eta_d_rate + k3.cwiseProduct(e3) - eta_rate;
  const Eigen::Vector3d eta_c_acceleration =
      eta_d_acceleration + e3 + k3.cwiseProduct(e4 - k3.cwiseProduct(e3)) + k4.cwiseProduct(e4);
  out->attitude_lyapunov = 0.5 * e3.squaredNorm() + 0.5 * e4.squaredNorm();
  const Eigen::Vector3d w_c_rate = w_matrix * eta_c_acceleration + euler_rate_matrix_derivative(eta, eta_rate) * eta_rate;
  const Eigen::Vector3d torque = inertia_ * w_c_rate + w.cross(inertia_ * w);

  out->requested_wrench << body_force, torque;
  out->saturated = allocation_.rotor_speeds_for(out->requested_wrench, &out->rotor_speed_command);
  chi_ += e1 * dt;
}

HexarotorState BacksteppingController::state_on_reference(const ReferencePoint& ref) const {
  HexarotorState x;
  x.position = ref.position;
  x.velocity = ref.velocity;
  const Eigen::Vector3d force = ref.acceleration + params_.gravity * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d eta, eta_rate, eta_acceleration, body_force;
  if (mode_ == ControlMode::kCascade) {
    const Attitude a = attitude_for_force(force, ref.jerk, ref.snap, ref.yaw, ref.yaw_rate, ref.yaw_acceleration);
    eta = a.angle;
    eta_rate = a.rate;
    eta_acceleration = a.acceleration;
    body_force = Eigen::Vector3d(0.0, 0.0, params_.mass * a.thrust);
  } else {
    eta = Eigen::Vector3d(0.0, 0.0, ref.yaw);
    eta_rate = Eigen::Vector3d(0.0, 0.0, ref.yaw_rate);
    eta_acceleration = Eigen::Vector3d(0.0, 0.0, ref.yaw_acceleration);
  }
  x.attitude = attitude_from_euler(eta);
  if (mode_ == ControlMode::kFullyActuated) body_force = x.rotation().transpose() * (params_.mass * force);
  const Eigen::Matrix3d w_matrix = euler_rate_matrix(eta);
  x.body_rates = w_matrix * eta_rate;
  const Eigen::Vector3d w_rate = w_matrix * eta_acceleration + euler_rate_matrix_derivative(eta, eta_rate) * eta_rate;
  Wrench wrench;
  wrench << body_force, inertia_ * w_rate + x.body_rates.cross(inertia_ * x.body_rates);
  allocation_.rotor_speeds_for(wrench, &x.rotor_speeds);
  return x;
}

}  // namespace uavbench::eval
