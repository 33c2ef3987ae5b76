#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

// The generalisation figures, per scene whose cells answered queries
// (docs/generalisation.md), as PNG and SVG in OUT/figures/, and the
// Markdown that shows them:
//  - generalisation_SCENE: each method's clean landing rate over the
//    queries (every seed) beside its time per query (median, with the p95
//    above it; log scale), methods side by side;
//  - query_paths_SCENE: a top view per method (its lowest seed) with the
//    flown paths of the first 20 queries, clean landings in colour, the
//    rest in grey, and each query's landing square.
std::string generalisation_figures_section(const std::filesystem::path& root, const std::filesystem::path& out,
                                           const std::vector<CellResult>& cells);

}  // namespace uavbench::report
