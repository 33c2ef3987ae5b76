#pragma once

#include <string>
#include <vector>

#include "uavbench/eval/tracking/path_tracker.hpp"

namespace uavbench::eval {

// Header of tracking.csv: time, reference and actual position and yaw
// (both unwrapped, continuous), roll and pitch, the errors (reference minus
// vehicle; yaw_error wrapped into (-pi, pi]), the rotor speeds.
std::string tracking_csv_header();

// The time series as CSV text (shortest round-trip form, at most max_digits10
// digits: docs/scene.md, "Paths").
std::string tracking_csv(const std::vector<TrackingSample>& series);

// Writes tracking_csv(series) atomically (temporary file, then rename).
void write_tracking_csv(const std::vector<TrackingSample>& series, const std::string& file);

}  // namespace uavbench::eval
