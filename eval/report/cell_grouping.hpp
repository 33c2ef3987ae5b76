#pragma once

// The report's cells grouped by scene and method (private to eval/report:
// suite_report.cpp, tracking_table.cpp).

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench::report {

using Cells = std::vector<const CellResult*>;

// Cells grouped by scene, then by method, both in order of first appearance
// (the suite file's order).
struct Grouping {
  std::vector<std::string> scenes;
  std::vector<std::string> methods;
  std::map<std::pair<std::string, std::string>, Cells> cells;  // (scene, method)
};

inline Grouping group(const std::vector<CellResult>& results) {
  Grouping g;
  for (const CellResult& r : results) {
    if (std::find(g.scenes.begin(), g.scenes.end(), r.scene) == g.scenes.end()) g.scenes.push_back(r.scene);
    if (std::find(g.methods.begin(), g.methods.end(), r.method) == g.methods.end()) g.methods.push_back(r.method);
    g.cells[{r.scene, r.method}].push_back(&r);
  }
  return g;
}

inline std::vector<double> collect(const Cells& cells, const std::function<double(const CellResult&)>& field) {
  std::vector<double> values;
  for (const CellResult* c : cells) values.push_back(field(*c));
  return values;
}

inline int count(const Cells& cells, const std::function<bool(const CellResult&)>& predicate) {
  return static_cast<int>(std::count_if(cells.begin(), cells.end(), [&](const CellResult* c) { return predicate(*c); }));
}

}  // namespace uavbench::report
