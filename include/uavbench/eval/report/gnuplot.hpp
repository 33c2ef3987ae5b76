#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace uavbench::report {

// `text` as a gnuplot string literal: single quotes, inner ones doubled.
std::string quoted(const std::string& text);

// "plot SERIES[0], SERIES[1], ...\n": one gnuplot plot command of them all.
std::string plot_command(const std::vector<std::string>& series);

// Runs one gnuplot script per terminal (PNG, SVG) and writes
// FIGURES/NAME.png and FIGURES/NAME.svg, each rendered to a temporary file
// beside its target and renamed, so an interrupted run never leaves half a
// figure. The scripts and gnuplot's log stay in FIGURES/data/ for whoever
// wants to redraw a figure by hand. `body` plots into "set output"; `size`
// is gnuplot's "W,H". InputError when gnuplot fails.
void render(const std::filesystem::path& figures, const std::string& name, const std::string& size, const std::string& body);

}  // namespace uavbench::report
