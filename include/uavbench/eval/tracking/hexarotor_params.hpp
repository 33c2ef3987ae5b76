#pragma once

#include <string>

#include <Eigen/Core>

namespace uavbench::eval {

// Physical parameters of the tilted hexarotor that tracks every path
// (docs/hexarotor.md, "Rotors and allocation", "Parameter set A (the
// defaults)"). Defaults are parameter set A:
// Flypulator's hexarotor (HaloCao/Flypulator_Matlab, Hexarotor/Parameter.m
// and IdealParameter.m) with the Rajappa-type tilt of Flypulator's code.
// Every field can be overridden from a vehicle YAML file (vehicle_file.hpp).
struct HexarotorParams {
  double mass = 4.85;                                        // [kg]
  Eigen::Vector3d inertia_diagonal{0.122, 0.123, 0.235};     // J = diag(...) [kg m²]
  double arm_length = 0.4;                                   // L [m]
  double thrust_coefficient = 5.6e-5;                        // k [N/(rad/s)²]
  double drag_coefficient = 1.1e-6;                          // b [N m/(rad/s)²]
  double tilt_alpha = 13.6 * 3.14159265358979323846 / 180.0; // alternating tilt about the arm [rad]
  double tilt_beta = 0.0;                                    // second tilt [rad] (our choice: 0)
  double omega_min = 0.0;                                    // [rad/s]
  double omega_max = 659.7;                                  // 6300 rpm [rad/s]
  double motor_time_constant = 0.05;                         // T_m [s] (Flypulator ROS); 0 = no lag
  double gravity = 9.81;                                     // g [m/s²], world z up

  Eigen::Matrix3d inertia() const { return inertia_diagonal.asDiagonal(); }
};

// Throws InputError naming `origin` and the field when a value has no
// physical sense (non-positive mass or inertia, omega_min >= omega_max, ...).
void validate_hexarotor_params(const HexarotorParams& params, const std::string& origin);

}  // namespace uavbench::eval
