#pragma once

#include <filesystem>
#include <string>

namespace uavbench::report {

// The paper's Fig. 7 for one tracked path, from the tracking.csv that
// `uavbench eval` writes: left, the reference (red, dotted) and the
// hexarotor (blue, solid) in x, y, z and yaw over time; right, the errors
// (reference minus vehicle) in millimetres and milliradians. Written as
// FIGURES/NAME.png and .svg (gnuplot.hpp's render). InputError when the
// file is not a tracking.csv.
void write_path_tracking_figure(const std::filesystem::path& tracking_csv, const std::filesystem::path& figures,
                                const std::string& name, const std::string& title);

}  // namespace uavbench::report
