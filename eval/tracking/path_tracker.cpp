#include "uavbench/eval/tracking/path_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "uavbench/eval/tracking/hexarotor_model.hpp"
#include "uavbench/eval/tracking/path_reference.hpp"

namespace uavbench::eval {

PathTracker::PathTracker(const HexarotorParams& params, const TrackerOptions& options)
    : params_(params), options_(options) {
  if (!(options.physics_rate > 0.0 && std::isfinite(options.physics_rate))) {
    throw std::invalid_argument("PathTracker: physics_rate must be > 0");
  }
  if (options.physics_steps_per_control < 1) throw std::invalid_argument("PathTracker: physics_steps_per_control must be >= 1");
  if (!(options.record_rate >= 0.0)) throw std::invalid_argument("PathTracker: record_rate must be >= 0");
  if (!(options.lost_position_error > 0.0)) throw std::invalid_argument("PathTracker: lost_position_error must be > 0");
}

void PathTracker::track(const Reference& reference, const CollisionWorld* world, TrackingResult* result,
                        const HexarotorState* initial_state) const {
  *result = TrackingResult{};
  const HexarotorModel model(params_);
  BacksteppingController controller(params_, options_.gains, options_.mode);
  const double physics_dt = 1.0 / options_.physics_rate;
  const double control_dt = control_period();
  const double t0 = reference.start_time();
  // Control ticks at t0, t0 + dt, ...; the last one at or just before the end.
  const auto ticks = static_cast<int>(std::floor((reference.end_time() - t0) / control_dt + 1e-9));
  const int record_every =
      options_.record_rate > 0.0 ? std::max(1, static_cast<int>(std::lround(1.0 / (options_.record_rate * control_dt)))) : 0;

  ReferencePoint ref;
  reference.evaluate(t0, &ref);
  HexarotorState state = controller.state_on_reference(ref);
  if (options_.start_from_hover) {
    state = HexarotorState{};
    state.position = ref.position;
    state.attitude = attitude_from_euler(Eigen::Vector3d(0.0, 0.0, ref.yaw));
    state.rotor_speeds.setConstant(model.hover_rotor_speed());
  }
  if (initial_state != nullptr) state = *initial_state;

  double sum_position = 0.0, sum_yaw = 0.0;
  int saturated = 0, tilt_limited = 0, measured = 0;
  result->min_clearance = std::numeric_limits<double>::infinity();
  result->reference_min_clearance = std::numeric_limits<double>::infinity();
  ControlOutput out;
  for (int tick = 0; tick <= ticks; ++tick) {
    const double t = t0 + tick * control_dt;
    reference.evaluate(t, &ref);
    controller.compute(ref, state, control_dt, &out);

    // Errors of the state at this tick (before the command acts).
    const Eigen::Vector3d euler = euler_angles(state.rotation());
    const Eigen::Vector3d position_error = ref.position - state.position;
    const double yaw_error = wrap_angle(ref.yaw - euler[2]);
    const double e = position_error.norm();
    if (!std::isfinite(e) || e > options_.lost_position_error) {
      result->lost = true;
      break;
    }
    ++measured;
    sum_position += e * e;
    sum_yaw += yaw_error * yaw_error;
    result->max_position_error = std::max(result->max_position_error, e);
    result->max_yaw_error = std::max(result->max_yaw_error, std::abs(yaw_error));
    const double tilt = std::acos(std::clamp(state.rotation()(2, 2), -1.0, 1.0));
    result->max_tilt = std::max(result->max_tilt, tilt);
    if (out.saturated) ++saturated;
    if (out.tilt_limited) ++tilt_limited;
    if (world != nullptr) {
      const Eigen::Vector3d& p = state.position;
      if (world->collides(p.x(), p.y(), p.z())) {
        result->collided = true;
        ++result->collision_ticks;
      }
      result->min_clearance = std::min(result->min_clearance, world->clearance(p.x(), p.y(), p.z()));
      const Eigen::Vector3d& r = ref.position;
      if (world->collides(r.x(), r.y(), r.z())) {
        result->reference_collided = true;
        ++result->reference_collision_ticks;
      }
      result->reference_min_clearance = std::min(result->reference_min_clearance, world->clearance(r.x(), r.y(), r.z()));
    }
    if (record_every > 0 && tick % record_every == 0) {
      TrackingSample row;
      row.t = t;
      row.reference_position = ref.position;
      row.reference_yaw = ref.yaw;
      row.position = state.position;
      row.euler = euler;
      row.position_error = position_error;
      row.yaw_error = yaw_error;
      row.rotor_speeds = state.rotor_speeds;
      result->series.push_back(row);
    }
    result->duration = t - t0;
    if (tick == ticks) break;
    for (int i = 0; i < options_.physics_steps_per_control; ++i) model.step(out.rotor_speed_command, physics_dt, &state);
  }
  result->control_ticks = measured;
  if (measured > 0) {
    result->rms_position_error = std::sqrt(sum_position / measured);
    result->rms_yaw_error = std::sqrt(sum_yaw / measured);
    result->saturated_fraction = static_cast<double>(saturated) / measured;
    result->tilt_limited_fraction = static_cast<double>(tilt_limited) / measured;
  }
}

}  // namespace uavbench::eval
