#include "uavbench/eval/report/locomotion_figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/report/gnuplot.hpp"
#include "uavbench/eval/report/locomotion_reference.hpp"
#include "uavbench/eval/report/report_figures.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench::report {

namespace fs = std::filesystem;

namespace {

// One method on one task: its cells, in seed order.
struct MethodCurves {
  std::string method;
  int method_index = 0;
  std::vector<const CellResult*> cells;
};

// What a figure draws of each evaluation: its mean return, or on a velocity
// goal its |v - v*| as well, the number the goal is about (a return mixes it
// with the healthy reward and the costs).
struct Quantity {
  std::string suffix;  // of the figure's name
  std::string title;
  std::string ylabel;
  double LocomotionCellResult::Evaluation::* field;
  bool zoo_lines;  // the zoo's returns, on a standard task
  // An error falls over decades (3 m/s for a standing HalfCheetah, 0.05 at
  // the end): on a log axis the late differences between methods show.
  bool log_axis;
};

const Quantity kReturn{"", "mean return", "evaluation return", &LocomotionCellResult::Evaluation::mean_return, true,
                         false};
const Quantity kVelocityError{"_velocity_error", "mean |v − v*|", "|v − v*| [m/s], mean over the episodes' steps",
                              &LocomotionCellResult::Evaluation::velocity_error, false, true};

// Every evaluation step any seed reached, with the mean, least and greatest
// value of the seeds evaluated there (the seeds of a method share their
// evaluation period, so they meet at every step but the last of a shorter
// run). Columns: env_steps mean min max seeds.
std::string curve_data(const MethodCurves& m, const Quantity& q) {
  std::map<std::uint64_t, std::vector<double>> at;
  for (const CellResult* c : m.cells) {
    for (const LocomotionCellResult::Evaluation& e : c->locomotion->evaluations) {
      if (!std::isnan(e.*q.field)) at[e.env_steps].push_back(e.*q.field);
    }
  }
  std::ostringstream data;
  data << "# env_steps mean min max seeds (" << q.title << ")\n";
  for (const auto& [steps, values] : at) {
    const Summary s = summarise(values);
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    data << steps << " " << format_double(s.mean) << " " << format_double(*low) << " " << format_double(*high) << " "
         << values.size() << "\n";
  }
  return data.str();
}

std::string task_figure(const fs::path& out, const std::string& scene, const std::vector<MethodCurves>& methods,
                        const Quantity& q) {
  const LocomotionCellResult& task = *methods.front().cells.front()->locomotion;
  const fs::path figures = out / "figures";
  const std::string name = "locomotion_" + suite_scene_key(scene) + q.suffix;
  std::vector<std::string> series;
  for (const MethodCurves& m : methods) {
    const fs::path file = figures / "data" / (name + "_" + m.method + ".dat");
    const std::string data = curve_data(m, q);
    write_file_atomically(file.string(), data);
    if (data.find('\n') + 1 == data.size()) continue;  // no evaluation yet
    const std::string colour = quoted(method_colour(m.method_index));
    series.push_back(quoted(file.string()) + " using 1:3:4 with filledcurves lc rgb " + colour + " notitle");
    series.push_back(quoted(file.string()) + " using 1:2 with linespoints pt 7 ps 0.4 lw 2 lc rgb " + colour + " title " +
                     quoted(m.method + " (" + count_of(m.cells.size(), "seed") + ")"));
  }
  if (series.empty()) return "";
  const std::optional<ZooAnchor> zoo = task.velocity_goal ? std::nullopt : zoo_anchor(task.task);
  if (zoo && q.zoo_lines) {
    series.push_back(format_double(zoo->sac) + " with lines dt 2 lw 1.5 lc rgb '#404040' title 'SB3 zoo SAC at 1 M steps (-v3)'");
    series.push_back(format_double(zoo->td3) + " with lines dt 4 lw 1.5 lc rgb '#404040' title 'SB3 zoo TD3 at 1 M steps (-v3)'");
  }
  std::ostringstream plot;
  plot << "set title " << quoted("Evaluations, " + scene + ": " + q.title + " over seeds (line) and their min–max (band)")
       << "\nset grid\nset xlabel 'environment steps'\nset ylabel " << quoted(q.ylabel) << "\nset format x '%.0f'\n"
       << "set rmargin 6\nset xrange [0:*]\n" << (q.log_axis ? "set logscale y\n" : "")
       << "set key below font ',9'\nset style fill transparent solid 0.2 noborder\n" << plot_command(series);
  render(figures, name, "860,520", plot.str());
  return name;
}

// A velocity goal's tracking: the training episodes that ended in the last
// tenth of each run's steps (its policy near the end, acting stochastically:
// the evaluations' per-episode velocities are not kept), target v* against
// the velocity reached; a fall is an open marker, since falling is how a
// policy most often misses a fast target. Columns: goal mean_velocity
// terminated env_steps seed.
std::string tracking_data(const MethodCurves& m) {
  std::ostringstream data;
  data << "# goal mean_velocity terminated env_steps seed (training episodes of the last 10 % of each run's steps)\n";
  for (const CellResult* c : m.cells) {
    const std::vector<LocomotionCellResult::GoalEpisode>& episodes = c->locomotion->goal_episodes;
    if (episodes.empty()) continue;
    const double from = 0.9 * static_cast<double>(episodes.back().env_steps);
    for (const LocomotionCellResult::GoalEpisode& e : episodes) {
      if (static_cast<double>(e.env_steps) <= from) continue;
      data << format_double(e.goal) << " " << format_double(e.mean_velocity) << " " << (e.terminated ? 1 : 0) << " "
           << e.env_steps << " " << c->seed << "\n";
    }
  }
  return data.str();
}

std::string tracking_figure(const fs::path& out, const std::string& scene, const std::vector<MethodCurves>& methods) {
  const fs::path figures = out / "figures";
  const std::string name = "locomotion_" + suite_scene_key(scene) + "_tracking";
  std::vector<std::string> series;
  for (const MethodCurves& m : methods) {
    const fs::path file = figures / "data" / (name + "_" + m.method + ".dat");
    const std::string data = tracking_data(m);
    write_file_atomically(file.string(), data);
    if (data.find('\n') + 1 == data.size()) continue;  // no episode in the window
    const std::string colour = quoted(method_colour(m.method_index));
    series.push_back(quoted(file.string()) + " using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.5 lc rgb " + colour +
                     " title " + quoted(m.method + ", time limit reached"));
    series.push_back(quoted(file.string()) + " using 1:($3 != 0 ? $2 : 1/0) with points pt 6 ps 0.7 lc rgb " + colour +
                     " title " + quoted(m.method + ", fell"));
  }
  if (series.empty()) return "";
  series.push_back("x with lines dt 2 lw 1.5 lc rgb '#404040' title 'v = v*'");
  std::ostringstream plot;
  plot << "set title " << quoted("Velocity tracking, " + scene + ": training episodes of each run's last 10 % of steps")
       << "\nset grid\nset xlabel 'target forward velocity v* [m/s]'\nset ylabel 'mean forward velocity of the episode [m/s]'"
       << "\nset key below font ',9'\nset size ratio -1\n" << plot_command(series);
  render(figures, name, "700,640", plot.str());
  return name;
}

}  // namespace

std::string locomotion_figures_section(const fs::path& out, const std::vector<CellResult>& cells) {
  std::vector<std::string> scenes;
  std::map<std::string, std::vector<MethodCurves>> by_scene;
  for (const CellResult& c : cells) {
    if (!c.locomotion) continue;
    if (!by_scene.count(c.scene)) scenes.push_back(c.scene);
    std::vector<MethodCurves>& methods = by_scene[c.scene];
    auto it = std::find_if(methods.begin(), methods.end(), [&](const MethodCurves& m) { return m.method == c.method; });
    if (it == methods.end()) {
      methods.push_back({c.method, c.method_index, {}});
      it = methods.end() - 1;
    }
    it->cells.push_back(&c);
  }
  if (scenes.empty()) return "";
  std::error_code ec;
  fs::create_directories(out / "figures" / "data", ec);
  if (ec) throw InputError((out / "figures").string() + ": cannot create: " + ec.message());
  std::ostringstream md;
  md << "### Learning curves\n\n"
        "Per task, each method's evaluations against environment steps: the mean over seeds, their min–max as a "
        "band, and on the standard tasks the SB3 zoo's SAC and TD3 at 1 M steps; on a velocity-goal variant also "
        "the evaluations' |v − v*|, and the tracking of each target velocity by the training episodes of the runs' "
        "last 10 % of steps (their policy acts stochastically; falls as open markers). The paper's Fig. 3 (its MuJoCo "
        "learning curves) cannot be read, since its image files are not in the paper's source, so it is not drawn "
        "beside ours.\n\n";
  for (const std::string& scene : scenes) {
    const std::vector<MethodCurves>& methods = by_scene[scene];
    std::vector<std::string> names = {task_figure(out, scene, methods, kReturn)};
    if (methods.front().cells.front()->locomotion->velocity_goal) {
      names.push_back(task_figure(out, scene, methods, kVelocityError));
      names.push_back(tracking_figure(out, scene, methods));
    }
    for (const std::string& name : names) {
      if (!name.empty()) md << "![" << name << "](figures/" << name << ".png) ([SVG](figures/" << name << ".svg))\n\n";
    }
  }
  return md.str();
}

}  // namespace uavbench::report
