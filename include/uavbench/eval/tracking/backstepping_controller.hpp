#pragma once

#include <string>

#include <Eigen/Core>

#include "uavbench/eval/tracking/hexarotor_model.hpp"
#include "uavbench/eval/tracking/hexarotor_params.hpp"
#include "uavbench/eval/tracking/reference.hpp"
#include "uavbench/eval/tracking/rotor_allocation.hpp"

namespace uavbench::eval {

// How the desired world force f_W is realised (docs/hexarotor.md, "Controller").
enum class ControlMode {
  kCascade,        // tilt the body: thrust |f_W| along body z, roll/pitch from f_W's direction (default)
  kFullyActuated,  // stay level: request f_B = Rᵀ f_W from the tilted rotors (gentle paths only)
};
std::string to_string(ControlMode mode);
// "cascade" or "fully_actuated"; false for anything else.
bool parse_control_mode(const std::string& text, ControlMode* mode);

// Gains and limits of the backstepping controller. The defaults are our own
// choice (docs/hexarotor.md, "Controller": its "Gains" paragraph also
// records what they give).
struct ControllerGains {
  double c1 = 2.0;      // position error gain
  double c2 = 3.0;      // velocity error gain
  // Integral gain. First suggested as 0.2, which leaves the integral
  // mode of the error dynamics, s³ + (c1 + c2) s² + (c1 c2 + 1 + lambda) s +
  // lambda c2, at s = -0.089: an 11 s tail, nearly a whole env1 path.
  // lambda = 1 moves it to s = -0.54 (docs/hexarotor.md).
  double lambda = 1.0;
  Eigen::Vector3d attitude_k3{6.0, 6.0, 3.0};  // roll, pitch, yaw angle error gains
  Eigen::Vector3d attitude_k4{8.0, 8.0, 4.0};  // roll, pitch, yaw rate error gains
  // Cascade mode: the desired tilt is kept below this (our choice) so that
  // asin/atan2 stay regular and the thrust keeps a vertical component; a
  // path that needs more is reported through tilt_limited.
  double max_tilt = 60.0 * 3.14159265358979323846 / 180.0;
};

// What one control tick computes (everything the tracker reports and the
// tests inspect).
struct ControlOutput {
  RotorVector rotor_speed_command = RotorVector::Zero();  // clamped, sent to the motors
  Wrench requested_wrench = Wrench::Zero();              // [f_B; tau_B] before allocation
  bool saturated = false;     // some rotor command was clamped to [omega_min, omega_max]
  bool tilt_limited = false;  // cascade: desired tilt capped at max_tilt
  Eigen::Vector3d desired_euler = Eigen::Vector3d::Zero();  // eta_d = (phi_d, theta_d, psi_d)
  Eigen::Vector3d position_error = Eigen::Vector3d::Zero(); // e1 = p_d - p
  Eigen::Vector3d velocity_error = Eigen::Vector3d::Zero(); // e2 = v_r - v
  double position_lyapunov = 0.0;  // V = ½|e1|² + ½ lambda |chi|² + ½|e2|²
  double attitude_lyapunov = 0.0;  // V_eta = ½|e3|² + ½|e4|²
};

// Integral backstepping for position (Bouabdallah & Siegwart 2007, "Full
// control of a quadrotor"; structure as Flypulator's "Integral
// Backstepping" block) and two-step backstepping for attitude on ZYX Euler
// angles (docs/hexarotor.md, "Controller"):
//
//   e1 = p_d - p,  chi = ∫ e1,  v_r = p_d' + c1 e1 + lambda chi,  e2 = v_r - v,
//   a_c = p_d'' + (1 - c1² + lambda) e1 + (c1 + c2) e2 - c1 lambda chi,
//   V = ½|e1|² + ½ lambda |chi|² + ½|e2|²,  V' = -c1|e1|² - c2|e2|²  when p'' = a_c;
//   f_W = m (a_c + g e3);
//   e3 = eta_d - eta,  e4 = eta_d' + K3 e3 - eta',
//   eta_c'' = eta_d'' + e3 + K3 (e4 - K3 e3) + K4 e4,
//   V_eta = ½|e3|² + ½|e4|²,  V_eta' = -K3|e3|² - K4|e4|²  when eta'' = eta_c'';
//   tau_B = J (W eta_c'' + W' eta') + w × J w,  w = W eta'.
//
// In cascade mode eta_d comes from f_W's direction and psi_d; its
// derivatives are carried through asin/atan2 with second-order jets, taking
// f_W' and f_W'' from the reference (p_d''', p_d'''') plus the error terms
// differentiated along the ideal closed loop (z = [chi, e1, e2] obeys
// z' = F z when p'' = a_c, so a_c' = p_d''' + G F z and a_c'' = p_d'''' +
// G F² z). That is our choice: exact when the attitude loop keeps up, and it
// needs no acceleration measurement.
//
// The rotor speeds are u = A⁻¹ [f_B; tau_B], omega = clamp(sqrt(u)); the
// controller runs at 250 Hz with a zero-order hold (Flypulator's rate).
class BacksteppingController {
 public:
  BacksteppingController(const HexarotorParams& params, const ControllerGains& gains, ControlMode mode);

  const ControllerGains& gains() const { return gains_; }
  ControlMode mode() const { return mode_; }

  // Clears the integral chi.
  void reset();

  // One control tick at the reference point `ref`: computes the rotor
  // commands from the measured state and then advances chi by dt.
  void compute(const ReferencePoint& ref, const HexarotorState& state, double dt, ControlOutput* output);

  // The state that sits exactly on the reference (position, velocity, the
  // feed-forward attitude and body rates, rotors at the feed-forward
  // wrench): where the tracked vehicle starts.
  HexarotorState state_on_reference(const ReferencePoint& ref) const;

 private:
  struct Attitude {
    Eigen::Vector3d angle, rate, acceleration;  // eta_d, eta_d', eta_d''
    double thrust = 0.0;
    bool tilt_limited = false;
  };
  // Desired attitude and thrust for a per-unit-mass force jet (cascade).
  Attitude attitude_for_force(const Eigen::Vector3d& f, const Eigen::Vector3d& f1, const Eigen::Vector3d& f2,
                              double yaw, double yaw_rate, double yaw_acceleration) const;

  HexarotorParams params_;
  ControllerGains gains_;
  ControlMode mode_;
  RotorAllocation allocation_;
  Eigen::Matrix3d inertia_;
  Eigen::Vector3d chi_ = Eigen::Vector3d::Zero();
};

// W(eta), mapping ZYX Euler rates to body rates (w = W eta'), and its time
// derivative along eta'.
Eigen::Matrix3d euler_rate_matrix(const Eigen::Vector3d& eta);
Eigen::Matrix3d euler_rate_matrix_derivative(const Eigen::Vector3d& eta, const Eigen::Vector3d& eta_rate);

}  // namespace uavbench::eval
