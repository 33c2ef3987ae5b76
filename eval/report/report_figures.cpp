#include "uavbench/eval/report/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "uavbench/eval/report/gnuplot.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::report {

namespace fs = std::filesystem;

namespace {

constexpr int kMovingAverageWindow = 20;  // the paper's "average of the last 20 rewards"
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
                                "#000000", "#aec7e8", "#98df8a", "#ff9896"};

std::string colour(int i) { return kColours[static_cast<std::size_t>(i) % (sizeof(kColours) / sizeof(kColours[0]))]; }

using CellsByScene = std::map<std::string, std::vector<const CellResult*>>;

// One representative cell per method and scene for path and tracking
// figures: the lowest seed, so that figures are stable as seeds are added.
std::vector<const CellResult*> first_seed_per_method(const std::vector<const CellResult*>& cells) {
  std::vector<const CellResult*> chosen;
  for (const CellResult* c : cells) {
    auto it = std::find_if(chosen.begin(), chosen.end(), [&](const CellResult* o) { return o->method == c->method; });
    if (it == chosen.end()) {
      chosen.push_back(c);
    } else if (c->seed < (*it)->seed) {
      *it = c;
    }
  }
  return chosen;
}

std::string learning_figure(const fs::path& root, const fs::path& out, const std::string& scene, const std::vector<const CellResult*>& cells) {
  std::vector<std::string> learners;
  std::map<std::string, std::vector<std::vector<double>>> returns;  // method -> seed -> episode
  std::map<std::string, int> method_index;  // the method's colour, the same in every figure
  bool left_out_starts = false;
  for (const CellResult* c : cells) {
    if (c->kind != "learner") continue;
    const fs::path curve = kTrainCurveFile.in_cell(root / c->dir);
    if (!fs::exists(curve)) continue;
    if (!returns.count(c->method)) learners.push_back(c->method);
    method_index[c->method] = c->method_index;
    // An episode started on a demonstration or at an exploring start is not
    // the scene's task (nor counted by the learning table): it is a gap, NaN.
    const CsvTable table = CsvTable::read(curve.string());
    std::vector<double> episode_returns = table.numbers(CurveColumns::kReturn);
    if (table.has_column(CurveColumns::kRandomStart)) {
      const std::vector<double> random_start = table.numbers(CurveColumns::kRandomStart);
      for (std::size_t e = 0; e < episode_returns.size(); ++e) {
        if (random_start[e] == 0.0) continue;
        episode_returns[e] = std::numeric_limits<double>::quiet_NaN();
        left_out_starts = true;
      }
    }
    returns[c->method].push_back(std::move(episode_returns));
  }
  if (learners.empty()) return "";
  // Mean return over the seeds that flew each episode from the scene's
  // start, per learner: what is drawn (NaN where none did).
  std::vector<std::vector<double>> means(learners.size());
  std::vector<std::vector<int>> seeds_at(learners.size());  // seeds counted at each episode
  std::vector<double> drawn;
  for (std::size_t m = 0; m < learners.size(); ++m) {
    const auto& seeds = returns[learners[m]];
    std::size_t episodes = 0;
    for (const auto& s : seeds) episodes = std::max(episodes, s.size());
    for (std::size_t e = 0; e < episodes; ++e) {
      double sum = 0.0;
      int n = 0;
      for (const auto& s : seeds) {
        if (e < s.size() && !std::isnan(s[e])) sum += s[e], ++n;
      }
      means[m].push_back(n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN());
      seeds_at[m].push_back(n);
      if (n > 0) drawn.push_back(means[m].back());
    }
  }
  const fs::path figures = out / "figures";
  std::string title = "Learning curves, " + scene;
  std::ostringstream range;
  if (!drawn.empty()) {
    // One shared scale; the worst episodes (hundreds of obstacle hits) would
    // squash the interesting part, so the axis starts at the 2nd percentile
    // of the drawn means, and the title says so.
    std::sort(drawn.begin(), drawn.end());
    const double low = drawn[static_cast<std::size_t>(0.02 * static_cast<double>(drawn.size() - 1))];
    const double high = drawn.back();
    const double pad = 0.05 * std::max(1.0, high - low);
    range << "set yrange [" << low - pad << ":" << high + pad << "]\n";
    if (drawn.front() < low - pad) title += " (the lowest 2% of the mean returns lie below the axis)";
  }
  std::ostringstream plot;
  // The key is the same in every panel and has no free corner to sit in
  // (curves fill them all on some scene), so it is the title's second line.
  const std::string key = "grey: the mean return over seeds; colour: its " + std::to_string(kMovingAverageWindow) +
                          "-episode average" +
                          (left_out_starts ? "; only episodes flown from the scene's start (not from a demonstration's state)" : "");
  plot << "set multiplot layout 1," << learners.size() << " title " << quoted(title) << ".\"\\n\"." << quoted(key) << "\n"
       << "set grid\nset xlabel 'episode'\nunset key\n" << range.str();
  for (std::size_t m = 0; m < learners.size(); ++m) {
    const std::size_t seeds = returns[learners[m]].size();
    std::ostringstream data;
    data << "# episode mean_return moving_average_" << kMovingAverageWindow << " seeds\n";
    std::vector<double> recent;  // the last kMovingAverageWindow drawn means
    for (std::size_t e = 0; e < means[m].size(); ++e) {
      if (std::isnan(means[m][e])) continue;  // a gap: gnuplot joins the drawn episodes around it
      recent.push_back(means[m][e]);
      if (recent.size() > static_cast<std::size_t>(kMovingAverageWindow)) recent.erase(recent.begin());
      double window = 0.0;
      for (double r : recent) window += r;
      data << e + 1 << " " << format_double(means[m][e]) << " " << format_double(window / static_cast<double>(recent.size()))
           << " " << seeds_at[m][e] << "\n";
    }
    const fs::path file = figures / "data" / ("learning_" + scene + "_" + learners[m] + ".dat");
    write_file_atomically(file.string(), data.str());
    plot << "set title " << quoted(learners[m] + " (" + count_of(seeds, "seed") + ")") << "\n"
         << (m == 0 ? "set ylabel 'return'\n" : "unset ylabel\n");
    plot << "plot " << quoted(file.string()) << " using 1:2 with lines lc rgb '#b0b0b0', " << quoted(file.string())
         << " using 1:3 with lines lw 2 lc rgb " << quoted(colour(method_index[learners[m]])) << "\n";
  }
  plot << "unset multiplot\n";
  const std::string name = "learning_" + scene;
  render(figures, name, std::to_string(420 * learners.size() + 60) + ",400", plot.str());
  return name;
}

fs::path final_path_file(const fs::path& root, const CellResult& c) {
  return uavbench::final_path_file(c.kind == "learner").in_cell(root / c.dir);
}

std::string path_title(const std::string& name, const CellResult& c) {
  return name + (c.success ? "" : ", no landing") + (c.collided ? ", collided" : "");
}

std::string paths_figure(const fs::path& root, const fs::path& out, const std::string& scene, const std::vector<const CellResult*>& cells) {
  const std::vector<const CellResult*> chosen = first_seed_per_method(cells);
  const Scene geometry = load_scene(chosen.front()->scene_ref);
  const fs::path figures = out / "figures";
  std::vector<std::string> series;
  std::vector<const CellResult*> drawn;
  for (const CellResult* cell : chosen) {
    const CellResult& c = *cell;
    const fs::path path = final_path_file(root, c);
    if (!fs::exists(path)) continue;
    drawn.push_back(cell);
    series.push_back(quoted(path.string()) + " using 'x':'y' with lines lw 2 lc rgb " + quoted(colour(c.method_index)) +
                     " title " + quoted(path_title(c.method, c)));
  }
  if (series.empty()) return "";
  std::ostringstream plot;
  plot << "set title " << quoted("Paths, " + scene + " (top view; lowest seed of each method)") << "\n"
       << scene_geometry(geometry, top_view_extent(geometry.bounds, drawn)) << "set key outside right top font ',9'\n";
  plot << "set datafile separator ','\n";
  plot << plot_command(series);
  const std::string name = "paths_" + scene;
  // Wide enough that a key of long labels ("…, no landing, collided")
  // leaves the square top view its room.
  render(figures, name, "900,600", plot.str());
  return name;
}

// One panel per learner with the final path of every seed: where the
// learners end up varies from seed to seed far more than where planners do.
std::string learner_paths_figure(const fs::path& root, const fs::path& out, const std::string& scene,
                                 const std::vector<const CellResult*>& cells) {
  std::vector<std::string> learners;
  std::map<std::string, std::vector<const CellResult*>> seeds;  // method -> its cells with a path
  for (const CellResult* c : cells) {
    if (c->kind != "learner" || !fs::exists(final_path_file(root, *c))) continue;
    if (!seeds.count(c->method)) learners.push_back(c->method);
    seeds[c->method].push_back(c);
  }
  if (learners.empty()) return "";
  const Scene geometry = load_scene(seeds[learners.front()].front()->scene_ref);
  std::vector<const CellResult*> drawn;
  for (const auto& [method, in_method] : seeds) drawn.insert(drawn.end(), in_method.begin(), in_method.end());
  std::ostringstream plot;
  plot << "set multiplot layout 1," << learners.size() << " title "
       << quoted("Final paths of the learners, " + scene + " (top view; every seed)") << "\n"
       << scene_geometry(geometry, top_view_extent(geometry.bounds, drawn))
       << "set key outside below font ',9'\nset datafile separator ','\n";
  for (std::size_t m = 0; m < learners.size(); ++m) {
    std::vector<const CellResult*>& in_method = seeds[learners[m]];
    std::sort(in_method.begin(), in_method.end(), [](const CellResult* a, const CellResult* b) { return a->seed < b->seed; });
    const int landed = static_cast<int>(std::count_if(in_method.begin(), in_method.end(), [](const CellResult* c) { return c->success; }));
    plot << "set title " << quoted(learners[m] + " (landed: " + std::to_string(landed) + " of " + count_of(in_method.size(), "seed") + ")") << "\n"
         << (m == 0 ? "set ylabel 'y [m]'\n" : "unset ylabel\n") << "plot ";
    for (std::size_t i = 0; i < in_method.size(); ++i) {
      const CellResult& c = *in_method[i];
      plot << (i ? ", " : "") << quoted(final_path_file(root, c).string()) << " using 'x':'y' with lines lw 2 lc rgb "
           << quoted(colour(static_cast<int>(i))) << " title " << quoted(path_title("seed " + std::to_string(c.seed), c));
    }
    plot << "\n";
  }
  plot << "unset multiplot\n";
  const std::string name = "learner_paths_" + scene;
  render(out / "figures", name, std::to_string(400 * learners.size() + 40) + ",500", plot.str());
  return name;
}

// Top of the position-error axis: a decade above the largest error, and no
// lower than a millimetre so that perfect tracking still reads as small.
double largest_error(const std::vector<std::pair<const CellResult*, fs::path>>& tracked) {
  double largest = 1e-3;
  for (const auto& [cell, file] : tracked) {
    for (double e : CsvTable::read(file.string()).numbers(TrackingColumns::kPosError)) largest = std::max(largest, e);
  }
  return std::pow(10.0, std::ceil(std::log10(largest)) + 0.0);
}

std::string tracking_figure(const fs::path& root, const fs::path& out, const std::string& scene, const std::vector<const CellResult*>& cells) {
  std::vector<std::pair<const CellResult*, fs::path>> tracked;
  std::string left_out;  // methods whose lowest seed keeps no tracking series
  for (const CellResult* c : first_seed_per_method(cells)) {
    if (c->seed > kLastTrackingFigureSeed) {
      if (c->evaluated) left_out += (left_out.empty() ? "" : ", ") + c->method;
      continue;
    }
    const fs::path file = kEvalTrackingFile.in_cell(root / c->dir);
    if (fs::exists(file)) tracked.emplace_back(c, file);
  }
  if (tracked.empty()) return "";
  std::string title = quoted("Tracking errors of the hexarotor, " + scene +
                             " (lowest seed of each method; position errors under 1e-7 m drawn at 1e-7)");
  if (!left_out.empty()) {  // a second line
    title += ".\"\\n\"." + quoted("not drawn (lowest seed > " + std::to_string(kLastTrackingFigureSeed) +
                                   ", no tracking kept): " + left_out);
  }
  const fs::path figures = out / "figures";
  std::ostringstream plot;
  plot << "set datafile separator ','\nset grid\nset key outside right top\nset lmargin at screen 0.1\nset rmargin at screen 0.78\n"
       << "set multiplot layout 2,1 title " << title << "\n"
       << "set ylabel 'position error [m]'\nunset xlabel\n"
       // Good tracking is millimetres, a lost vehicle metres: one log scale shows both.
       << "set logscale y\nset format y '10^{%L}'\nset yrange [1e-7:" << largest_error(tracked) << "]\n";
  // `floor` lifts values below it onto it: a perfectly tracked straight
  // path has errors of 1e-14 m, which a log axis cannot show at all.
  // The yaw error is signed; its size is what the table's max and RMS speak of.
  auto series = [&](const std::string& column, const std::string& floor, bool titled) {
    std::string value = "(abs(column('" + column + "')))";  // column: a TrackingColumns name
    if (!floor.empty()) value = "(" + value + " > " + floor + " ? " + value + " : " + floor + ")";
    std::string s = "plot ";
    for (std::size_t i = 0; i < tracked.size(); ++i) {
      s += (i ? ", " : "") + quoted(tracked[i].second.string()) + " using (column('" + TrackingColumns::kT + "')):" + value +
           " with lines lw 1.5 lc rgb " + quoted(colour(tracked[i].first->method_index)) +
           (titled ? " title " + quoted(tracked[i].first->method) : std::string(" notitle"));
    }
    return s + "\n";
  };
  // One key for both panels (the colours are the same), and the same right
  // margin for both, so that their time axes line up.
  plot << series(TrackingColumns::kPosError, "1e-7", true) << "unset logscale y\nset yrange [0:*]\nset format y '%g'\nset ylabel '|yaw error| [rad]'\nset xlabel 'time [s]'\n"
       << series(TrackingColumns::kYawError, "", false)
       << "unset multiplot\n";
  const std::string name = "tracking_" + scene;
  render(figures, name, "860,560", plot.str());
  return name;
}

}  // namespace

std::string method_colour(int method_index) { return colour(method_index); }

// The region a top view shows: the scene's bounds, widened in 5 m steps to
// take in paths that leave them (the paper has no walls, and a learner's
// final path may circle outside), but by no more than a third of the bounds'
// span per side, so that paths that flew off do not shrink the scene.
Bounds top_view_extent(const Bounds& bounds, const std::vector<const CellResult*>& drawn) {
  constexpr double kStep = 5.0;
  Bounds view = bounds;
  auto widen = [&](Range& range, const Range& limit, double value) {
    const double most = (limit.hi - limit.lo) / 3.0;
    if (value < range.lo) range.lo = std::max(limit.lo - most, kStep * std::floor(value / kStep));
    if (value > range.hi) range.hi = std::min(limit.hi + most, kStep * std::ceil(value / kStep));
  };
  for (const CellResult* c : drawn) {
    if (!c->path_x || !c->path_y) continue;
    for (double x : {c->path_x->lo, c->path_x->hi}) widen(view.x, bounds.x, x);
    for (double y : {c->path_y->lo, c->path_y->hi}) widen(view.y, bounds.y, y);
  }
  return view;
}

std::string scene_geometry(const Scene& geometry, const Bounds& view, bool nominal_start_and_goal) {
  std::ostringstream plot;
  plot << "set size ratio -1\nset grid\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
       << "set xrange [" << view.x.lo << ":" << view.x.hi << "]\n"
       << "set yrange [" << view.y.lo << ":" << view.y.hi << "]\n";
  int object = 1;
  for (const Cylinder& o : geometry.obstacles) {
    plot << "set object " << object++ << " circle at " << o.x << "," << o.y << " size " << o.radius
         << " fc rgb '#e06060' fs solid 0.6 noborder\n";
    // The reward's margin d² - r² <= c3 is a circle of radius sqrt(r² + c3).
    plot << "set object " << object++ << " circle at " << o.x << "," << o.y << " size "
         << std::sqrt(o.radius * o.radius + geometry.reward.c3) << " fs empty border lc rgb '#e06060' dt 2\n";
  }
  if (!nominal_start_and_goal) return plot.str();
  const Goal goal = geometry.goal.nominal();
  plot << "set object " << object++ << " rectangle from " << goal.x - geometry.landing.lx << ","
       << goal.y - geometry.landing.ly << " to " << goal.x + geometry.landing.lx << "," << goal.y + geometry.landing.ly
       << " fc rgb '#40a040' fs solid 0.8 noborder\n";
  const UavState start = geometry.start.nominal();
  plot << "set label 1 'start' at " << start.x << "," << start.y << " offset 1,0.5\n"
       << "set label 2 'landing' at " << goal.x << "," << goal.y << " offset 1,-0.8\n";
  return plot.str();
}

std::string figures_section(const fs::path& root, const fs::path& out, const std::vector<CellResult>& cells) {
  std::error_code ec;
  fs::create_directories(out / "figures" / "data", ec);
  if (ec) throw InputError((out / "figures").string() + ": cannot create: " + ec.message());
  std::vector<std::string> scenes;
  CellsByScene by_scene;
  for (const CellResult& c : cells) {
    if (!by_scene.count(c.scene)) scenes.push_back(c.scene);
    by_scene[c.scene].push_back(&c);
  }
  std::ostringstream md;
  md << "## Figures\n\n";
  for (const std::string& scene : scenes) {
    const std::vector<const CellResult*>& in_scene = by_scene[scene];
    md << "### " << scene << "\n\n";
    for (const std::string& name : {learning_figure(root, out, scene, in_scene), paths_figure(root, out, scene, in_scene),
                                    learner_paths_figure(root, out, scene, in_scene),
                                    tracking_figure(root, out, scene, in_scene)}) {
      if (!name.empty()) md << "![" << name << "](figures/" << name << ".png) ([SVG](figures/" << name << ".svg))\n\n";
    }
  }
  return md.str();
}

}  // namespace uavbench::report
