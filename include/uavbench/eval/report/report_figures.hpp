#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uavbench/env/scene.hpp"
#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// Draws the report's figures with gnuplot, as PNG and SVG in OUT/figures/
// (each written to a temporary name and renamed), and returns the Markdown
// that shows them:
//  - learning curves: return per episode, mean over seeds, with the
//    20-episode moving average (the paper's Figs. 4 and 6);
//  - top views: obstacles, their reward margins, the landing square and each
//    method's path (the paper's Figs. 5, 8, 9, 10), and the learners' final
//    paths of every seed, a panel per learner;
//  - tracking errors over time (the paper's Fig. 7).
// from the cells of the suite in `root`,
std::string figures_section(const std::filesystem::path& root, const std::filesystem::path& out,
                            const std::vector<CellResult>& cells);

// The colour of the method at `method_index` in the suite file: a method
// has the same colour in every figure of a report.
std::string method_colour(int method_index);

// The scene in gnuplot: axes over `view`, each obstacle with its reward
// margin and, with `nominal_start_and_goal`, the landing square and the
// start and goal labels (a randomised scene's figures draw each query's).
std::string scene_geometry(const Scene& geometry, const Bounds& view, bool nominal_start_and_goal = true);

// The region a top view shows: `bounds`, widened in 5 m steps to take in
// the final paths of `drawn` (their path_x, path_y), by at most a third of
// the bounds' span per side.
Bounds top_view_extent(const Bounds& bounds, const std::vector<const CellResult*>& drawn);

}  // namespace uavbench::report
