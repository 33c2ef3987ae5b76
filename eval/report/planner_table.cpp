#include "uavbench/eval/report/planner_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"

namespace uavbench::report {

namespace {

struct PlannerCells {
  std::string scene, method;
  std::vector<const CellResult*> cells;
};

// In order of first appearance: scenes, then methods (the suite file's order).
std::vector<PlannerCells> planner_groups(const std::vector<CellResult>& results) {
  std::vector<std::string> scenes, methods;
  for (const CellResult& r : results) {
    if (r.kind != "planner") continue;
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
  }
  std::vector<PlannerCells> groups;
  for (const std::string& scene : scenes) {
    for (const std::string& method : methods) {
      PlannerCells g{scene, method, {}};
      for (const CellResult& r : results) {
        if (r.kind == "planner" && r.scene == scene && r.method == method) g.cells.push_back(&r);
      }
      if (!g.cells.empty()) groups.push_back(std::move(g));
    }
  }
  return groups;
}

// "exact 8, approximate 1, no_path 1": what the planners said, in their words.
std::string statuses(const std::vector<const CellResult*>& cells) {
  std::map<std::string, int> counts;
  for (const CellResult* c : cells) ++counts[c->plan_status.empty() ? c->status : c->plan_status];
  std::string text;
  for (const auto& [status, n] : counts) text += (text.empty() ? "" : ", ") + status + " " + std::to_string(n);
  return text;
}

}  // namespace

std::string planner_section(const std::vector<CellResult>& results, std::string* csv) {
  csv->clear();
  const std::vector<PlannerCells> groups = planner_groups(results);
  if (groups.empty()) return "";
  *csv = "scene,planner,cells,clean_landings,return_median,return_best,min_clearance_median,planning_time_s_median,"
         "first_solution_s_median,dubins_max_deviation_m_median,statuses\n";
  std::ostringstream md;
  md << "## Planners in detail\n\n"
        "Return and clearance over each planner's clean landings (median and best); planning time and time to the "
        "first landing path are medians over all seeds. Anytime planners use the whole time limit, so their planning "
        "time is the limit and their first solution says when they first had a path to fly. For the Dubins planners "
        "the last column is the largest xy distance of the flown path from the geometric Dubins path (median over "
        "seeds). The statuses are the planners' own words.\n\n";
  std::string scene;
  std::vector<std::vector<std::string>> rows;
  auto flush = [&] {
    if (rows.empty()) return;
    md << "### " << scene << "\n\n"
       << markdown_table({"planner", "landed clean", "return median", "best return", "min clearance median [m]",
                          "planning time median [s]", "first solution median [s]", "flown vs Dubins max dev. median [m]",
                          "statuses"},
                         rows)
       << "\n";
    rows.clear();
  };
  for (const PlannerCells& g : groups) {
    if (g.scene != scene) flush();
    scene = g.scene;
    std::vector<double> returns, clearances, planning, first, deviation;
    int clean = 0;
    for (const CellResult* c : g.cells) {
      planning.push_back(c->planning_time_s);
      first.push_back(c->time_to_first_solution_s);
      deviation.push_back(c->dubins_max_deviation_m);
      if (!(c->success && !c->collided)) continue;
      ++clean;
      returns.push_back(c->total_return);
      clearances.push_back(c->min_clearance);
    }
    const double best = returns.empty() ? std::nan("") : *std::max_element(returns.begin(), returns.end());
    const std::string said = statuses(g.cells);
    rows.push_back({g.method, fraction(clean, g.cells.size()), fixed(median(returns), 3), fixed(best, 3),
                    fixed(median(clearances), 3), fixed(median(planning), 2), fixed(median(first), 2),
                    fixed(median(deviation), 2), said});
    *csv += g.scene + "," + g.method + "," + std::to_string(g.cells.size()) + "," + std::to_string(clean) + "," +
            csv_number(median(returns)) + "," + csv_number(best) + "," + csv_number(median(clearances)) + "," +
            csv_number(median(planning)) + "," + csv_number(median(first)) + "," + csv_number(median(deviation)) +
            "," + csv_text(said) + "\n";
  }
  flush();
  return md.str();
}

}  // namespace uavbench::report
