#include "uavbench/eval/tracking/vehicle_file.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/yaml_reader.hpp"
#include "uavbench/eval/tracking/backstepping_controller.hpp"

namespace uavbench::eval {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// Optional fields set in place: the shared strict reader (YamlReader: one
// line naming file, field and reason) with the vehicle file's defaults
// kept where a key is absent.
class VehicleReader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  void number(const YAML::Node& map, const std::string& section, const char* key, double* value) const {
    if (map[key]) *value = YamlReader::number(map[key], section + "." + key);
  }
  void positive(const YAML::Node& map, const std::string& section, const char* key, double* value) const {
    if (map[key]) *value = YamlReader::positive(map[key], section + "." + key);
  }
  void integer(const YAML::Node& map, const std::string& section, const char* key, int* value) const {
    if (!map[key]) return;
    const int v = positive_integer(map[key], section + "." + key);
    if (v > 1000000) fail(section + "." + key, "expected a whole number in [1, 1000000]");
    *value = v;
  }
  void boolean(const YAML::Node& map, const std::string& section, const char* key, bool* value) const {
    if (map[key]) *value = YamlReader::boolean(map[key], section + "." + key);
  }
};

void read_hexarotor(const YAML::Node& h, const VehicleReader& r, HexarotorParams* p) {
  r.expect_map(h, "hexarotor", {"mass", "inertia", "arm_length", "thrust_coefficient", "drag_coefficient",
                                "tilt_alpha_deg", "tilt_beta_deg", "omega_min", "omega_max",
                                "motor_time_constant", "gravity"});
  r.number(h, "hexarotor", "mass", &p->mass);
  if (const YAML::Node j = h["inertia"]) {
    if (!j.IsSequence() || j.size() != 3) r.fail("hexarotor.inertia", "expected [Jxx, Jyy, Jzz] (principal moments, kg m^2)");
    for (std::size_t i = 0; i < 3; ++i) {
      double v = 0.0;
      if (!j[i].IsScalar() || !parse_finite_double(j[i].Scalar(), &v)) {
        r.fail("hexarotor.inertia[" + std::to_string(i) + "]", "expected a finite number");
      }
      p->inertia_diagonal[static_cast<Eigen::Index>(i)] = v;
    }
  }
  r.number(h, "hexarotor", "arm_length", &p->arm_length);
  r.number(h, "hexarotor", "thrust_coefficient", &p->thrust_coefficient);
  r.number(h, "hexarotor", "drag_coefficient", &p->drag_coefficient);
  double alpha_deg = p->tilt_alpha / kDegree, beta_deg = p->tilt_beta / kDegree;
  r.number(h, "hexarotor", "tilt_alpha_deg", &alpha_deg);
  r.number(h, "hexarotor", "tilt_beta_deg", &beta_deg);
  if (h["tilt_alpha_deg"]) p->tilt_alpha = alpha_deg * kDegree;
  if (h["tilt_beta_deg"]) p->tilt_beta = beta_deg * kDegree;
  r.number(h, "hexarotor", "omega_min", &p->omega_min);
  r.number(h, "hexarotor", "omega_max", &p->omega_max);
  r.number(h, "hexarotor", "motor_time_constant", &p->motor_time_constant);
  r.number(h, "hexarotor", "gravity", &p->gravity);
}

void read_controller(const YAML::Node& c, const VehicleReader& r, TrackerOptions* t) {
  r.expect_map(c, "controller", {"mode", "c1", "c2", "lambda", "roll_pitch_k3", "roll_pitch_k4", "yaw_k3", "yaw_k4",
                                 "max_tilt_deg"});
  if (const YAML::Node m = c["mode"]) {
    if (!m.IsScalar() || !parse_control_mode(m.Scalar(), &t->mode)) {
      r.fail("controller.mode", "expected cascade or fully_actuated");
    }
  }
  ControllerGains& g = t->gains;
  r.positive(c, "controller", "c1", &g.c1);
  r.positive(c, "controller", "c2", &g.c2);
  r.number(c, "controller", "lambda", &g.lambda);
  if (c["lambda"] && !(g.lambda >= 0.0)) r.fail("controller.lambda", "must be >= 0, got " + format_double(g.lambda));
  double k = g.attitude_k3[0];
  r.positive(c, "controller", "roll_pitch_k3", &k);
  g.attitude_k3.head<2>().setConstant(k);
  k = g.attitude_k4[0];
  r.positive(c, "controller", "roll_pitch_k4", &k);
  g.attitude_k4.head<2>().setConstant(k);
  r.positive(c, "controller", "yaw_k3", &g.attitude_k3[2]);
  r.positive(c, "controller", "yaw_k4", &g.attitude_k4[2]);
  double tilt_deg = g.max_tilt / kDegree;
  r.number(c, "controller", "max_tilt_deg", &tilt_deg);
  if (c["max_tilt_deg"]) {
    if (!(tilt_deg > 0.0 && tilt_deg < 85.0)) r.fail("controller.max_tilt_deg", "must lie in (0, 85) degrees");
    g.max_tilt = tilt_deg * kDegree;
  }
}

void read_simulation(const YAML::Node& s, const VehicleReader& r, TrackerOptions* t) {
  r.expect_map(s, "simulation", {"physics_rate", "physics_steps_per_control", "start_from_hover", "record_rate"});
  r.positive(s, "simulation", "physics_rate", &t->physics_rate);
  r.integer(s, "simulation", "physics_steps_per_control", &t->physics_steps_per_control);
  r.boolean(s, "simulation", "start_from_hover", &t->start_from_hover);
  r.number(s, "simulation", "record_rate", &t->record_rate);
  if (s["record_rate"] && !(t->record_rate >= 0.0)) r.fail("simulation.record_rate", "must be >= 0 (0: no time series)");
  // Rates a hexarotor simulation can mean: below these the controller acts
  // less than once a second and a path is tracked by a handful of ticks (or
  // none); above, one path takes hours.
  if (!(t->physics_rate >= 10.0 && t->physics_rate <= 1e6)) {
    r.fail("simulation.physics_rate", "must lie in [10, 1e6] Hz, got " + format_double(t->physics_rate));
  }
  const double control_rate = t->physics_rate / t->physics_steps_per_control;
  if (!(control_rate >= 1.0)) {
    r.fail("simulation.physics_steps_per_control", "gives a control rate of " + format_double(control_rate) +
                                                       " Hz; the controller must act at least once a second");
  }
  if (t->record_rate > t->physics_rate) {
    r.fail("simulation.record_rate", "exceeds the physics rate (" + format_double(t->physics_rate) + " Hz)");
  }
}

}  // namespace

VehicleConfig parse_vehicle_yaml(const std::string& yaml_text, const std::string& origin) {
  const YAML::Node root = YamlReader(origin).load(yaml_text);
  VehicleConfig config;
  const VehicleReader r(origin);
  if (root.IsNull()) return config;  // an empty file: all defaults
  try {
    r.expect_map(root, "", {"hexarotor", "controller", "simulation"});
    if (const YAML::Node h = root["hexarotor"]) read_hexarotor(h, r, &config.hexarotor);
    if (const YAML::Node c = root["controller"]) read_controller(c, r, &config.tracker);
    if (const YAML::Node s = root["simulation"]) read_simulation(s, r, &config.tracker);
  } catch (const YAML::Exception& e) {
    // yaml-cpp throws on shapes the reader did not expect.
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": malformed vehicle file: " + e.msg);
  }
  validate_hexarotor_params(config.hexarotor, origin);
  return config;
}

VehicleConfig load_vehicle_file(const std::string& file) { return parse_vehicle_yaml(read_file(file), file); }

std::string vehicle_to_yaml(const VehicleConfig& c) {
  const HexarotorParams& h = c.hexarotor;
  const ControllerGains& g = c.tracker.gains;
  auto f = [](double v) { return format_double(v); };
  std::ostringstream out;
  out << "hexarotor:\n"
      << "  mass: " << f(h.mass) << "\n"
      << "  inertia: [" << f(h.inertia_diagonal[0]) << ", " << f(h.inertia_diagonal[1]) << ", " << f(h.inertia_diagonal[2]) << "]\n"
      << "  arm_length: " << f(h.arm_length) << "\n"
      << "  thrust_coefficient: " << f(h.thrust_coefficient) << "\n"
      << "  drag_coefficient: " << f(h.drag_coefficient) << "\n"
      << "  tilt_alpha_deg: " << f(h.tilt_alpha / kDegree) << "\n"
      << "  tilt_beta_deg: " << f(h.tilt_beta / kDegree) << "\n"
      << "  omega_min: " << f(h.omega_min) << "\n"
      << "  omega_max: " << f(h.omega_max) << "\n"
      << "  motor_time_constant: " << f(h.motor_time_constant) << "\n"
      << "  gravity: " << f(h.gravity) << "\n"
      << "controller:\n"
      << "  mode: " << to_string(c.tracker.mode) << "\n"
      << "  c1: " << f(g.c1) << "\n"
      << "  c2: " << f(g.c2) << "\n"
      << "  lambda: " << f(g.lambda) << "\n"
      << "  roll_pitch_k3: " << f(g.attitude_k3[0]) << "\n"
      << "  roll_pitch_k4: " << f(g.attitude_k4[0]) << "\n"
      << "  yaw_k3: " << f(g.attitude_k3[2]) << "\n"
      << "  yaw_k4: " << f(g.attitude_k4[2]) << "\n"
      << "  max_tilt_deg: " << f(g.max_tilt / kDegree) << "\n"
      << "simulation:\n"
      << "  physics_rate: " << f(c.tracker.physics_rate) << "\n"
      << "  physics_steps_per_control: " << c.tracker.physics_steps_per_control << "\n"
      << "  start_from_hover: " << (c.tracker.start_from_hover ? "true" : "false") << "\n"
      << "  record_rate: " << f(c.tracker.record_rate) << "\n";
  return out.str();
}

}  // namespace uavbench::eval
