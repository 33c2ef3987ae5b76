#pragma once

#include <vector>

#include <Eigen/Core>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/eval/tracking/backstepping_controller.hpp"
#include "uavbench/eval/tracking/hexarotor_model.hpp"
#include "uavbench/eval/tracking/hexarotor_params.hpp"
#include "uavbench/eval/tracking/reference.hpp"

namespace uavbench::eval {

// How a reference is flown: RK4 at 1 kHz, control at 250 Hz (docs/hexarotor.md,
// "Simulation and control rates").
struct TrackerOptions {
  ControlMode mode = ControlMode::kCascade;
  ControllerGains gains;
  double physics_rate = 1000.0;  // RK4 steps per second
  int physics_steps_per_control = 4;  // 1000 / 4 = 250 Hz control, zero-order hold
  bool start_from_hover = false;  // level and at rest at the first reference point instead of on it
  double record_rate = 50.0;      // rows per second of the time series (0: none)
  // The vehicle counts as lost, and the run stops, when the position error
  // exceeds this: errors past it say nothing more about tracking.
  double lost_position_error = 20.0;
};

// One row of tracking.csv.
struct TrackingSample {
  double t = 0.0;
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
  double reference_yaw = 0.0;  // unwrapped, as the reference
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();  // roll, pitch, yaw (wrapped)
  Eigen::Vector3d position_error = Eigen::Vector3d::Zero();  // p_d - p
  double yaw_error = 0.0;  // wrap(psi_d - psi)
  RotorVector rotor_speeds = RotorVector::Zero();
};

// What tracking one reference gives. Errors are taken at every control tick.
struct TrackingResult {
  double rms_position_error = 0.0;  // [m]
  double max_position_error = 0.0;
  double rms_yaw_error = 0.0;       // [rad]
  double max_yaw_error = 0.0;
  double saturated_fraction = 0.0;    // control ticks with any rotor clamped
  double tilt_limited_fraction = 0.0; // control ticks with the desired tilt capped
  double max_tilt = 0.0;              // largest tilt of the body z axis flown [rad]
  bool collided = false;              // the tracked vehicle's body sphere hit an obstacle (FCL)
  int collision_ticks = 0;
  double min_clearance = 0.0;         // of the tracked vehicle; +infinity without obstacles
  // The smooth reference itself checked at every tick: a path that keeps
  // its clearance only at its 0.1 s samples may cut an obstacle between
  // them, which is no tracking error. Compare with `collided`.
  bool reference_collided = false;
  int reference_collision_ticks = 0;
  double reference_min_clearance = 0.0;
  bool lost = false;                  // stopped at TrackerOptions::lost_position_error
  int control_ticks = 0;
  double duration = 0.0;              // [s] flown
  std::vector<TrackingSample> series; // at TrackerOptions::record_rate
};

// Flies the hexarotor under the backstepping controller along `reference`
// from its start to its end time and measures how well it follows.
// `world` (may be null) decides tracked-vehicle collisions and clearance with
// the same FCL world as the replay. Throws std::invalid_argument on bad
// options.
class PathTracker {
 public:
  PathTracker(const HexarotorParams& params, const TrackerOptions& options);

  const TrackerOptions& options() const { return options_; }
  double control_period() const { return options_.physics_steps_per_control / options_.physics_rate; }

  // `initial_state` (may be null) replaces the start on the reference (or
  // from hover): for step responses and convergence checks.
  void track(const Reference& reference, const CollisionWorld* world, TrackingResult* result,
             const HexarotorState* initial_state = nullptr) const;

 private:
  HexarotorParams params_;
  TrackerOptions options_;
};

}  // namespace uavbench::eval
