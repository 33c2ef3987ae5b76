#include "uavbench/eval/tracking/vehicle_file.hpp"

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench::eval {
namespace {

// The message of the InputError that parsing `yaml` throws ("" if none).
std::string error_of(const std::string& yaml) {
  try {
    parse_vehicle_yaml(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(VehicleFileTest, EmptyFileGivesTheDocumentedDefaults) {
  const VehicleConfig c = parse_vehicle_yaml("", "empty.yaml");
  EXPECT_EQ(c.hexarotor.mass, 4.85);
  EXPECT_EQ(c.hexarotor.omega_max, 659.7);
  EXPECT_EQ(c.tracker.mode, ControlMode::kCascade);
  EXPECT_EQ(c.tracker.gains.c1, 2.0);
  EXPECT_EQ(c.tracker.physics_rate, 1000.0);
}

TEST(VehicleFileTest, FieldsOverrideDefaults) {
  const VehicleConfig c = parse_vehicle_yaml(
      "hexarotor: {mass: 3.0, inertia: [0.1, 0.1, 0.15], tilt_alpha_deg: 0}\n"
      "controller: {mode: fully_actuated, c1: 15, c2: 50, lambda: 60, yaw_k3: 5}\n"
      "simulation: {start_from_hover: true, record_rate: 10}\n",
      "v.yaml");
  EXPECT_EQ(c.hexarotor.mass, 3.0);
  EXPECT_EQ(c.hexarotor.inertia_diagonal.z(), 0.15);
  EXPECT_EQ(c.hexarotor.tilt_alpha, 0.0);
  EXPECT_EQ(c.tracker.mode, ControlMode::kFullyActuated);
  EXPECT_EQ(c.tracker.gains.lambda, 60.0);
  EXPECT_EQ(c.tracker.gains.attitude_k3.z(), 5.0);
  EXPECT_EQ(c.tracker.gains.attitude_k3.x(), 6.0);
  EXPECT_TRUE(c.tracker.start_from_hover);
  EXPECT_EQ(c.tracker.record_rate, 10.0);
}

TEST(VehicleFileTest, WrittenYamlReadsBack) {
  VehicleConfig c;
  c.hexarotor.mass = 5.5;
  c.tracker.gains.c2 = 7.0;
  const VehicleConfig back = parse_vehicle_yaml(vehicle_to_yaml(c), "round-trip");
  EXPECT_EQ(back.hexarotor.mass, 5.5);
  EXPECT_EQ(back.tracker.gains.c2, 7.0);
  EXPECT_NEAR(back.hexarotor.tilt_alpha, c.hexarotor.tilt_alpha, 1e-15);
  EXPECT_NEAR(back.tracker.gains.max_tilt, c.tracker.gains.max_tilt, 1e-15);
}

TEST(VehicleFileTest, BadFilesAreRefusedNamingFileFieldAndReason) {
  struct Case {
    const char* yaml;
    const char* expected;  // part of the message
  };
  const Case cases[] = {
      {"hexarotor: {mas: 4}", "bad.yaml: field 'hexarotor.mas': unknown field"},
      {"hexarotor: {mass: heavy}", "field 'hexarotor.mass': expected a finite number, got 'heavy'"},
      {"hexarotor: {mass: -1}", "field 'hexarotor.mass': must be a finite number > 0"},
      {"hexarotor: {inertia: [1, 2]}", "field 'hexarotor.inertia': expected [Jxx, Jyy, Jzz]"},
      {"hexarotor: {inertia: [0.1, 0.1, 0.5]}", "triangle inequality"},
      {"hexarotor: {omega_min: 700}", "field 'hexarotor.omega_max': must exceed omega_min"},
      {"hexarotor: {omega_max: 200}", "cannot hover"},
      {"hexarotor: {tilt_alpha_deg: 75}", "field 'hexarotor.tilt_alpha_deg'"},
      {"hexarotor: {motor_time_constant: -0.1}", "field 'hexarotor.motor_time_constant'"},
      {"controller: {mode: sideways}", "field 'controller.mode': expected cascade or fully_actuated"},
      {"controller: {c1: 0}", "field 'controller.c1': must be > 0"},
      {"controller: {max_tilt_deg: 90}", "field 'controller.max_tilt_deg'"},
      {"simulation: {physics_steps_per_control: 2.5}", "field 'simulation.physics_steps_per_control'"},
      {"simulation: {start_from_hover: yes please}", "expected true or false"},
      // Rates that tracked no sample at all, or would take hours.
      {"simulation: {physics_rate: 1e-9}", "field 'simulation.physics_rate': must lie in [10, 1e6] Hz"},
      {"simulation: {physics_rate: 1e12}", "field 'simulation.physics_rate': must lie in [10, 1e6] Hz"},
      {"simulation: {physics_rate: 100, physics_steps_per_control: 1000}", "at least once a second"},
      {"simulation: {physics_steps_per_control: 0}", "field 'simulation.physics_steps_per_control': must be > 0"},
      {"simulation: {record_rate: 1e9}", "field 'simulation.record_rate': exceeds the physics rate"},
      {"vehicle: {}", "field 'vehicle': unknown field"},
      {"hexarotor: {[1, 2]: 3}", "field 'hexarotor': a key that is a list or a mapping"},  // found by fuzz/
      {"[1, 2]", "expected a mapping"},
      {"hexarotor: {mass: [", "not valid YAML"},
      {"hexarotor: {mass: 4, mass: 5}", "field 'hexarotor.mass': given twice"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.yaml);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.yaml << " gave: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  }
}

TEST(VehicleFileTest, MissingFileIsAnInputError) {
  EXPECT_THROW(load_vehicle_file("/nonexistent/vehicle.yaml"), InputError);
}

}  // namespace
}  // namespace uavbench::eval
