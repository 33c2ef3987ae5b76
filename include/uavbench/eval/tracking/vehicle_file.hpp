#pragma once

#include <string>

#include "uavbench/eval/tracking/hexarotor_params.hpp"
#include "uavbench/eval/tracking/path_tracker.hpp"

namespace uavbench::eval {

// What a vehicle file sets: the hexarotor and how it is controlled.
struct VehicleConfig {
  HexarotorParams hexarotor;
  TrackerOptions tracker;
};

// Vehicle YAML (`uavbench eval --vehicle FILE.yaml`), every section and
// field optional, defaults those of HexarotorParams and TrackerOptions:
//
//   hexarotor: {mass, inertia: [Jxx, Jyy, Jzz], arm_length, thrust_coefficient,
//               drag_coefficient, tilt_alpha_deg, tilt_beta_deg, omega_min,
//               omega_max, motor_time_constant, gravity}
//   controller: {mode: cascade|fully_actuated, c1, c2, lambda,
//                roll_pitch_k3, roll_pitch_k4, yaw_k3, yaw_k4, max_tilt_deg}
//   simulation: {physics_rate, physics_steps_per_control, start_from_hover, record_rate}
//
// Every field is checked; unknown fields, wrong types and values without
// physical sense throw InputError naming the file, the field and the reason.
VehicleConfig parse_vehicle_yaml(const std::string& yaml_text, const std::string& origin);
VehicleConfig load_vehicle_file(const std::string& file);

// YAML that parse_vehicle_yaml reads back to the same configuration (angles
// to within the rounding of the degree conversion).
std::string vehicle_to_yaml(const VehicleConfig& config);

}  // namespace uavbench::eval
