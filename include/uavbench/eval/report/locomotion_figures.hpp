#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// The MuJoCo section's figures (docs/mujoco.md, "In suites and reports"),
// as PNG and SVG in OUT/figures/, and the Markdown that shows them: per
// MuJoCo task, locomotion_<scene directory> (e.g. locomotion_mujoco-hopper),
// the evaluation's mean return against environment steps, one line per
// method (the mean over seeds, with their min–max as a band), and on the
// standard tasks the SB3 zoo's SAC and TD3 at 1 M steps as horizontal
// lines; on a velocity-goal variant also locomotion_<scene directory>
// _velocity_error, the evaluations' mean |v - v*| the same way, and
// ..._tracking, target against reached velocity of the training episodes
// of each run's last tenth of steps. Each line's
// numbers are in figures/data/<figure>_<method>.dat. "" without MuJoCo cells.
std::string locomotion_figures_section(const std::filesystem::path& out, const std::vector<CellResult>& cells);

}  // namespace uavbench::report
