#include "uavbench/eval/tracking/hexarotor_params.hpp"

#include <cmath>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench::eval {

void validate_hexarotor_params(const HexarotorParams& p, const std::string& origin) {
  auto fail = [&](const std::string& field, const std::string& reason) {
    throw InputError(origin + ": field 'hexarotor." + field + "': " + reason);
  };
  auto positive = [&](double v, const char* field) {
    if (!(std::isfinite(v) && v > 0.0)) fail(field, "must be a finite number > 0, got " + format_double(v));
  };
  positive(p.mass, "mass");
  for (int i = 0; i < 3; ++i) positive(p.inertia_diagonal[i], ("inertia[" + std::to_string(i) + "]").c_str());
  // A rigid body's principal moments obey the triangle inequality.
  const Eigen::Vector3d& j = p.inertia_diagonal;
  if (j[0] + j[1] < j[2] || j[1] + j[2] < j[0] || j[0] + j[2] < j[1]) {
    fail("inertia", "principal moments violate the triangle inequality (no rigid body has them)");
  }
  positive(p.arm_length, "arm_length");
  positive(p.thrust_coefficient, "thrust_coefficient");
  if (!(std::isfinite(p.drag_coefficient) && p.drag_coefficient >= 0.0)) {
    fail("drag_coefficient", "must be a finite number >= 0, got " + format_double(p.drag_coefficient));
  }
  // Beyond 60 degrees a rotor gives more side force than lift; that is not a
  // hexarotor that hovers any more.
  constexpr double kMaxTilt = 60.0 * 3.14159265358979323846 / 180.0;
  if (!(std::abs(p.tilt_alpha) <= kMaxTilt)) fail("tilt_alpha_deg", "must lie in [-60, 60] degrees");
  if (!(std::abs(p.tilt_beta) <= kMaxTilt)) fail("tilt_beta_deg", "must lie in [-60, 60] degrees");
  if (!(std::isfinite(p.omega_min) && p.omega_min >= 0.0)) {
    fail("omega_min", "must be a finite number >= 0, got " + format_double(p.omega_min));
  }
  positive(p.omega_max, "omega_max");
  if (!(p.omega_min < p.omega_max)) fail("omega_max", "must exceed omega_min (" + format_double(p.omega_min) + ")");
  if (!(std::isfinite(p.motor_time_constant) && p.motor_time_constant >= 0.0)) {
    fail("motor_time_constant", "must be a finite number >= 0, got " + format_double(p.motor_time_constant));
  }
  positive(p.gravity, "gravity");
  // The vehicle must be able to hover: six rotors at omega_max lift more than m g.
  const double max_lift = 6.0 * p.thrust_coefficient * std::cos(p.tilt_alpha) * std::cos(p.tilt_beta) * p.omega_max * p.omega_max;
  if (!(max_lift > p.mass * p.gravity)) {
    fail("omega_max", "six rotors at omega_max lift " + format_double(max_lift) + " N, less than m g = " +
                          format_double(p.mass * p.gravity) + " N: the vehicle cannot hover");
  }
}

}  // namespace uavbench::eval
