#include "uavbench/eval/report/generalisation_figures.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/wilson_interval.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"
#include "uavbench/eval/report/generalisation_table.hpp"
#include "uavbench/eval/report/gnuplot.hpp"
#include "uavbench/eval/report/report_figures.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/time_profile.hpp"

namespace uavbench::report {

namespace fs = std::filesystem;

namespace {

constexpr int kQueriesDrawn = 20;

struct MethodQueries {
  std::string method;
  std::vector<const CellResult*> cells;
};

std::vector<MethodQueries> methods_of(const std::vector<const CellResult*>& cells) {
  std::vector<MethodQueries> methods;
  for (const CellResult* c : cells) {
    auto it = std::find_if(methods.begin(), methods.end(), [&](const MethodQueries& m) { return m.method == c->method; });
    if (it == methods.end()) {
      methods.push_back({c->method, {}});
      it = methods.end() - 1;
    }
    it->cells.push_back(c);
  }
  return methods;
}

std::string success_and_time_figure(const fs::path& out, const std::string& scene, const std::vector<MethodQueries>& methods) {
  std::ostringstream data;
  data << "# index method clean_rate_percent answer_s_median answer_s_p95 clean_ci95_low_percent clean_ci95_high_percent\n";
  for (std::size_t i = 0; i < methods.size(); ++i) {
    int clean = 0, asked = 0;
    std::vector<double> times;
    for (const CellResult* c : methods[i].cells) {
      clean += static_cast<int>(std::count(c->query_clean.begin(), c->query_clean.end(), true));
      asked += static_cast<int>(c->query_clean.size());
      times.insert(times.end(), c->query_answer_s.begin(), c->query_answer_s.end());
    }
    const RateInterval ci = asked ? wilson_interval(clean, asked) : RateInterval{0.0, 0.0};
    data << i << " \"" << methods[i].method << "\" " << format_double(asked ? 100.0 * clean / asked : 0.0) << " "
         << format_double(eval::quantile(times, 0.5)) << " " << format_double(eval::quantile(times, 0.95)) << " "
         << format_double(100.0 * ci.low) << " " << format_double(100.0 * ci.high) << "\n";
  }
  const fs::path figures = out / "figures";
  const fs::path file = figures / "data" / ("generalisation_" + scene + ".dat");
  write_file_atomically(file.string(), data.str());
  std::ostringstream plot;
  plot << "set multiplot layout 1,2 title " << quoted("Held-out queries, " + scene + ": clean landings and time per answer") << "\n"
       << "set style fill solid 0.7 noborder\nset boxwidth 0.6\nset grid y\nunset key\n"
       << "set xtics rotate by -30 font ',9'\nset xrange [-0.6:" << static_cast<double>(methods.size()) - 0.4 << "]\n"
       << "set title 'clean landings (every seed), 95% Wilson interval'\nset ylabel 'queries [%]'\nset yrange [0:105]\n"
       << "plot " << quoted(file.string()) << " using 1:3:xtic(2) with boxes lc rgb '#2ca02c', '' using 1:3:6:7 with yerrorbars pt 7 ps 0 lc rgb '#000000', "
          "'' using 1:7:(sprintf('%.0f', $3)) with labels offset 0,0.7 font ',9'\n"
       << "set title 'time per answer: median (bar), p95 (black square)'\nset ylabel 'seconds'\nset logscale y\nset format y '10^{%L}'\nset yrange [*:*]\n"
       << "plot " << quoted(file.string()) << " using 1:4:xtic(2) with boxes lc rgb '#1f77b4', '' using 1:5 with points pt 5 ps 1.2 lc rgb '#000000'\n"
       << "unset multiplot\n";
  const std::string name = "generalisation_" + scene;
  render(figures, name, "1000,460", plot.str());
  return name;
}

std::string query_paths_figure(const fs::path& root, const fs::path& out, const std::string& scene,
                               const std::vector<MethodQueries>& methods) {
  std::vector<const CellResult*> drawn;  // the lowest seed of each method, with its files
  for (const MethodQueries& m : methods) {
    const CellResult* lowest = *std::min_element(m.cells.begin(), m.cells.end(),
                                                 [](const CellResult* a, const CellResult* b) { return a->seed < b->seed; });
    if (fs::exists(kQueriesPathsFile.in_cell(root / lowest->dir))) drawn.push_back(lowest);
  }
  if (drawn.empty()) return "";
  const Scene geometry = load_scene(drawn.front()->scene_ref);
  const fs::path figures = out / "figures";
  std::ostringstream plot;
  plot << "set multiplot layout 1," << drawn.size() << " title "
       << quoted("First " + std::to_string(kQueriesDrawn) + " queries, " + scene +
                 ", top view: blue lands clean, grey does not; green squares: landing squares, black dots: starts")
       << "\n"
       << scene_geometry(geometry, geometry.bounds, false) << "unset key\n";
  for (std::size_t m = 0; m < drawn.size(); ++m) {
    const CellResult& c = *drawn[m];
    const std::vector<eval::QueryOutcome> outcomes = eval::read_query_outcomes_csv(kQueriesOutcomesFile.in_cell(root / c.dir).string());
    const CsvTable paths = CsvTable::read(kQueriesPathsFile.in_cell(root / c.dir).string());
    // Blank lines between queries, so that gnuplot lifts the pen.
    std::ostringstream clean, other, goals;
    int previous = -1, clean_drawn = 0;
    for (std::size_t row = 0; row < paths.rows(); ++row) {
      const int query = static_cast<int>(paths.number(row, "query"));
      if (query >= kQueriesDrawn) continue;
      const bool landed_clean = query < static_cast<int>(outcomes.size()) && outcomes[static_cast<std::size_t>(query)].clean;
      std::ostringstream& to = landed_clean ? clean : other;
      if (query != previous) {
        to << "\n";
        clean_drawn += landed_clean ? 1 : 0;
      }
      previous = query;
      to << format_double(paths.number(row, "x")) << " " << format_double(paths.number(row, "y")) << "\n";
    }
    int asked = 0;
    for (const eval::QueryOutcome& o : outcomes) {
      if (o.query >= kQueriesDrawn) continue;
      ++asked;
      goals << format_double(o.goal.x) << " " << format_double(o.goal.y) << " " << format_double(o.start.x) << " "
            << format_double(o.start.y) << "\n";
    }
    const std::string stem = "query_paths_" + scene + "_" + c.method;
    const fs::path clean_file = figures / "data" / (stem + "_clean.dat");
    const fs::path other_file = figures / "data" / (stem + "_other.dat");
    const fs::path goals_file = figures / "data" / (stem + "_goals.dat");
    write_file_atomically(clean_file.string(), "# x y of the clean landings' paths\n" + clean.str());
    write_file_atomically(other_file.string(), "# x y of the other paths\n" + other.str());
    write_file_atomically(goals_file.string(), "# goal_x goal_y start_x start_y\n" + goals.str());
    plot << "set title " << quoted(c.method + " (seed " + std::to_string(c.seed) + "): " + std::to_string(clean_drawn) + " of " +
                                   std::to_string(asked) + " clean")
         << "\n"
         << (m == 0 ? "set ylabel 'y [m]'\n" : "unset ylabel\n")
         << "plot " << quoted(other_file.string()) << " using 1:2 with lines lw 1 lc rgb '#a0a0a0', "
         << quoted(clean_file.string()) << " using 1:2 with lines lw 1.2 lc rgb '#1f77b4', "
         << quoted(goals_file.string()) << " using 1:2:(" << geometry.landing.lx << "):(" << geometry.landing.ly
         << ") with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', "
         << quoted(goals_file.string()) << " using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'\n";
  }
  plot << "unset multiplot\n";
  const std::string name = "query_paths_" + scene;
  // Wide enough for the title with two panels as well.
  render(figures, name, std::to_string(std::max<std::size_t>(380 * drawn.size() + 60, 900)) + ",460", plot.str());
  return name;
}

}  // namespace

namespace {

// The figures of the scenes' query file `file_number`: for a further file
// K, named SCENE-queries-K, without the drawn paths (the first file's draw
// the policies' flights).
std::string figures_of_query_file(const fs::path& root, const fs::path& out, const std::vector<CellResult>& cells,
                                  std::size_t file_number) {
  std::vector<std::string> scenes;
  std::map<std::string, std::vector<const CellResult*>> by_scene;
  for (const CellResult& c : cells) {
    if (!c.has_queries) continue;
    if (!by_scene.count(c.scene)) scenes.push_back(c.scene);
    by_scene[c.scene].push_back(&c);
  }
  // The bars have the LABEL+fallback rows of the table; the drawn paths
  // are queries/'s, the policies' own.
  const std::vector<CellResult> with_fallback = with_fallback_cells(cells);
  std::map<std::string, std::vector<const CellResult*>> bars_by_scene;
  for (const CellResult& c : with_fallback) {
    if (c.has_queries) bars_by_scene[c.scene].push_back(&c);
  }
  std::ostringstream md;
  for (const std::string& scene : scenes) {
    const std::vector<MethodQueries> methods = methods_of(by_scene[scene]);
    std::string key = scene;
    if (file_number > 1) key.append("-").append(queries_step_files(file_number, false).step);
    for (const std::string& name : {success_and_time_figure(out, key, methods_of(bars_by_scene[scene])),
                                    file_number > 1 ? std::string() : query_paths_figure(root, out, scene, methods),
                                    time_profile_figure(out, key, by_scene[scene])}) {
      if (!name.empty()) md << "![" << name << "](figures/" << name << ".png) ([SVG](figures/" << name << ".svg))\n\n";
    }
  }
  return md.str();
}

}  // namespace

std::string generalisation_figures_section(const fs::path& root, const fs::path& out, const std::vector<CellResult>& cells) {
  std::string md = figures_of_query_file(root, out, cells, 1);
  for (std::size_t k = 2; k <= query_file_count(cells); ++k) {
    const std::string figures = figures_of_query_file(root, out, cells_on_query_file(cells, k), k);
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "text" + std::string.
    if (!figures.empty()) md.append("Query file ").append(std::to_string(k)).append(" of each scene:\n\n").append(figures);
  }
  return md;
}

}  // namespace uavbench::report
