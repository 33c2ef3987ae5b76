// Tracking in Python: a path flown by the tilted hexarotor under the
// backstepping controller, as `uavbench eval` tracks it (docs/hexarotor.md),
// with the GIL released while it flies.
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "errors.hpp"
#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/eval/tracking/path_reference.hpp"
#include "uavbench/eval/tracking/path_tracker.hpp"
#include "uavbench/eval/tracking/vehicle_file.hpp"

namespace py = pybind11;

namespace uavbench::python {

namespace {

constexpr double kRadiansToDegrees = 180.0 / 3.14159265358979323846;

// The tracking figures of eval/summary.json (track_*), by the same names;
// with a scene, obstacles count for the tracked vehicle's collisions.
py::dict track(const Path& path, const Scene* scene, const std::optional<std::string>& vehicle_file) {
  eval::VehicleConfig vehicle;
  if (vehicle_file) {
    require_existing(*vehicle_file, *vehicle_file + ": cannot read: No such file or directory");
    vehicle = eval::load_vehicle_file(*vehicle_file);
  }
  // With a scene, what `uavbench eval` tracks: the path's torques replayed
  // in it (the same states for an honest path, to rounding).
  if (path.empty()) throw InputError("path: has no samples");
  const eval::PathReference reference(
      scene ? fly(*scene, path.samples.front().state, scene->goal.nominal(), path.torques()).path : path);
  const std::optional<CollisionWorld> world = scene ? std::optional<CollisionWorld>(CollisionWorld(*scene)) : std::nullopt;
  const eval::PathTracker tracker(vehicle.hexarotor, vehicle.tracker);
  eval::TrackingResult r;
  {
    py::gil_scoped_release released;
    tracker.track(reference, world ? &*world : nullptr, &r);
  }
  py::dict out;
  out["track_rms_pos"] = r.rms_position_error;
  out["track_max_pos"] = r.max_position_error;
  out["track_rms_yaw"] = r.rms_yaw_error;
  out["track_max_yaw"] = r.max_yaw_error;
  out["track_saturated_fraction"] = r.saturated_fraction;
  out["track_tilt_limited_fraction"] = r.tilt_limited_fraction;
  out["track_max_tilt_deg"] = r.max_tilt * kRadiansToDegrees;
  out["track_collided"] = r.collided;
  out["track_collision_ticks"] = r.collision_ticks;
  out["track_min_clearance"] = r.min_clearance;
  out["track_reference_collided"] = r.reference_collided;
  out["track_reference_min_clearance"] = r.reference_min_clearance;
  out["track_lost"] = r.lost;
  out["track_duration_s"] = r.duration;
  out["track_mode"] = eval::to_string(vehicle.tracker.mode);
  return out;
}

}  // namespace

void bind_tracking(py::module_& module) {
  module.def("track", &track, py::arg("path"), py::arg("scene") = nullptr, py::arg("vehicle") = py::none(),
             "Tracking errors of the hexarotor flying `path` (eval/summary.json's track_* figures)");
}

}  // namespace uavbench::python
