#include "uavbench/eval/report/tracking_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "cell_grouping.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"
#include "uavbench/eval/tracking/vehicle_file.hpp"

namespace uavbench::report {

namespace {

// The bar for "negligible" tracking errors (the paper's Fig. 7).
constexpr double kTrackedRmsPosition = 0.05;  // m
constexpr double kTrackedRmsYaw = 0.05;       // rad

// Why the tilt limit was hit, when it can be said: a steady turn at speed
// v1 and yaw rate psi_dot needs tan(tilt) = v1 psi_dot / g (docs/hexarotor.md),
// so the default 60° cap holds turns up to g tan(60°) / v1. Only for the
// default vehicle, whose cap and g the report knows.
double held_turn_rate(const CellResult& r, double speed) {
  if (r.vehicle != "default" || !(speed > 0.0)) return CellResult::kMissing;
  const eval::VehicleConfig vehicle;
  return vehicle.hexarotor.gravity * std::tan(vehicle.tracker.gains.max_tilt) / speed;
}

// The share of the path's states that turn faster than the tilt cap holds.
double share_past_tilt_cap(const CellResult& r, double speed) {
  const double held = held_turn_rate(r, speed);
  if (std::isnan(held) || r.path_yaw_rates.empty()) return CellResult::kMissing;
  const auto past = std::count_if(r.path_yaw_rates.begin(), r.path_yaw_rates.end(), [&](double rate) { return rate > held; });
  return static_cast<double>(past) / static_cast<double>(r.path_yaw_rates.size());
}

std::string tilt_limit_cause(const CellResult& r, double speed) {
  const double held = held_turn_rate(r, speed);
  if (std::isnan(held) || std::isnan(r.path_max_yaw_rate)) return "";
  const double cap_deg = eval::VehicleConfig{}.tracker.gains.max_tilt * 180.0 / 3.14159265358979323846;
  return " (the path turns at up to " + fixed(r.path_max_yaw_rate, 1) + " rad/s; at " + fixed(speed, 0) +
         " m/s the " + fixed(cap_deg, 0) + "° cap holds " + fixed(held, 1) + " rad/s)";
}

// Whether the hexarotor flew the path, and if not, why: the first thing a
// reader of a bad tracking number wants to know. `speed` is the scene's v1
// (NaN when its scene cannot be loaded). No commas: it is a CSV field too.
std::string tracking_verdict(const CellResult& r, double speed) {
  if (r.status == "no_path") return "no path";
  if (!r.evaluated || std::isnan(r.track_rms_pos)) return "not tracked";
  std::vector<std::string> reasons;
  if (r.track_lost) reasons.push_back("lost");
  if (r.collided) {
    reasons.push_back("path hits an obstacle");
  } else if (r.track_reference_collided) {
    // Collision-free at its samples, but the smooth curve through them cuts a corner of an obstacle.
    reasons.push_back("path clips an obstacle between its samples");
  } else if (r.track_collided) {
    reasons.push_back("vehicle strays into an obstacle");
  }
  if (std::isnan(r.tilt_limited_fraction) || std::isnan(r.saturated_fraction)) reasons.push_back("limits not recorded");
  if (r.tilt_limited_fraction > 0.01) {
    reasons.push_back("tilt limit " + fixed(100 * r.tilt_limited_fraction, 0) + "% of ticks" + tilt_limit_cause(r, speed));
  }
  if (r.saturated_fraction > 0.01) reasons.push_back("rotors saturated " + fixed(100 * r.saturated_fraction, 0) + "% of ticks");
  if (r.track_rms_pos > kTrackedRmsPosition) reasons.push_back("RMS position > 5 cm");
  if (r.track_rms_yaw > kTrackedRmsYaw) reasons.push_back("RMS yaw > 0.05 rad");
  if (reasons.empty()) return "tracked";
  std::string joined;
  for (const std::string& reason : reasons) joined += (joined.empty() ? "" : "; ") + reason;
  return joined;
}

}  // namespace

std::string tracking_section(const std::vector<CellResult>& cells, std::string* csv) {
  const Grouping g = group(cells);
  std::ostringstream md;
  *csv = "scene,method,seed,success,return,track_rms_pos,track_max_pos,track_rms_yaw,track_max_yaw,"
         "saturated_fraction,tilt_limited_fraction,track_collided,reference_collided,lost,path_max_yaw_rate,"
         "share_past_tilt_cap,verdict\n";
  std::vector<std::vector<std::string>> rows;
  std::map<std::string, double> speeds;  // scene_ref -> v1
  auto speed_of = [&](const CellResult& r) {
    if (!speeds.count(r.scene_ref)) {
      try {
        speeds[r.scene_ref] = load_scene(r.scene_ref).kinematics.v1;
      } catch (const InputError&) {
        speeds[r.scene_ref] = CellResult::kMissing;  // a scene file moved since: no explanation, still a verdict
      }
    }
    return speeds[r.scene_ref];
  };
  for (const std::string& scene : g.scenes) {
    for (const std::string& method : g.methods) {
      auto it = g.cells.find({scene, method});
      if (it == g.cells.end()) continue;
      for (const CellResult* r : it->second) {
        const std::string verdict = tracking_verdict(*r, speed_of(*r));
        const double past_cap = share_past_tilt_cap(*r, speed_of(*r));
        rows.push_back({scene, method, std::to_string(r->seed), r->success ? "yes" : "no", fixed(r->total_return, 3),
                        fixed(r->track_rms_pos * 100, 2), fixed(r->track_max_pos * 100, 2), fixed(r->track_rms_yaw, 4),
                        fixed(r->track_max_yaw, 4), fixed(100 * r->tilt_limited_fraction, 1),
                        fixed(100 * r->saturated_fraction, 1), r->track_collided ? "yes" : "no",
                        fixed(r->path_max_yaw_rate, 2), fixed(100 * past_cap, 0), verdict});
        *csv += scene + "," + method + "," + std::to_string(r->seed) + "," + (r->success ? "1" : "0") + "," +
                csv_number(r->total_return) + "," + csv_number(r->track_rms_pos) + "," + csv_number(r->track_max_pos) +
                "," + csv_number(r->track_rms_yaw) + "," + csv_number(r->track_max_yaw) + "," +
                csv_number(r->saturated_fraction) + "," + csv_number(r->tilt_limited_fraction) + "," +
                (r->track_collided ? "1" : "0") + "," + (r->track_reference_collided ? "1" : "0") + "," +
                (r->track_lost ? "1" : "0") + "," + csv_number(r->path_max_yaw_rate) + "," + csv_number(past_cap) + "," +
                verdict + "\n";
      }
    }
  }
  md << "## Tracking, cell by cell\n\n"
        "The tilted hexarotor under backstepping control flying each cell's path. \"tracked\" means no collision, "
        "RMS errors within 5 cm and 0.05 rad (the bar for the paper's \"negligible\" errors of Fig. 7) and neither "
        "the tilt limit nor the rotor limits active on more than 1% of the control ticks; otherwise the verdict says "
        "what went wrong. A path that itself runs through an obstacle is not the vehicle's fault. \"max turn\" is the "
        "path's largest yaw rate; a steady turn at speed v1 needs tan(tilt) = v1 psi_dot / g, so the default 60° cap "
        "holds g tan(60°) / v1, and \"past cap\" is the share of the path's states that turn faster than that "
        "(default vehicle only).\n\n"
     << markdown_table({"scene", "method", "seed", "success", "return", "RMS pos [cm]", "max pos [cm]",
                        "RMS yaw [rad]", "max yaw [rad]", "tilt-limited [%]", "rotor-saturated [%]",
                        "tracked collision", "max turn [rad/s]", "past cap [%]", "verdict"},
                       rows)
     << "\n";
  return md.str();
}

}  // namespace uavbench::report
