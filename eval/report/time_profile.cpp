#include "uavbench/eval/report/time_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "uavbench/core/io.hpp"
#include "uavbench/core/wilson_interval.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"
#include "uavbench/eval/report/gnuplot.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"

namespace uavbench::report {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A method's cells on the scene, pooled: the label's every seed.
BudgetPoint pooled(const std::string& method, const std::vector<const CellResult*>& cells) {
  BudgetPoint p;
  p.method = method;
  std::vector<double> returns, times;
  for (const CellResult* c : cells) {
    if (c->method != method) continue;
    p.time_limit_s = c->query_time_limit_s;
    p.clean += static_cast<int>(std::count(c->query_clean.begin(), c->query_clean.end(), true));
    p.asked += static_cast<int>(c->query_clean.size());
    for (double r : c->query_returns) {
      if (!std::isnan(r)) returns.push_back(r);
    }
    times.insert(times.end(), c->query_answer_s.begin(), c->query_answer_s.end());
  }
  p.mean_return = summarise(returns).mean;
  p.answer_s_median = eval::quantile(times, 0.5);
  p.answer_s_mean = summarise(times).mean;
  return p;
}

std::string percent_with_interval(const BudgetPoint& p) {
  if (p.asked == 0) return "–";
  return fixed(100.0 * p.rate(), 1) + "% (" + fraction(p.clean, static_cast<std::size_t>(p.asked)) + ") " +
         wilson_interval_text(p.clean, p.asked, 1);
}

// The learners' labels among the cells, in order, with their cells.
std::vector<std::pair<std::string, std::vector<const CellResult*>>> learners_of(const std::vector<const CellResult*>& cells) {
  std::vector<std::pair<std::string, std::vector<const CellResult*>>> learners;
  for (const CellResult* c : cells) {
    if (c->kind != "learner") continue;
    auto it = std::find_if(learners.begin(), learners.end(), [&](const auto& l) { return l.first == c->method; });
    if (it == learners.end()) {
      learners.push_back({c->method, {}});
      it = learners.end() - 1;
    }
    it->second.push_back(c);
  }
  return learners;
}

}  // namespace

double BudgetPoint::rate() const { return asked ? static_cast<double>(clean) / asked : kNaN; }

std::vector<TimeProfile> time_profiles(const std::vector<const CellResult*>& scene_cells) {
  std::vector<TimeProfile> profiles;
  std::vector<std::string> labels_seen;
  for (const CellResult* c : scene_cells) {
    if (c->kind != "planner" || std::isnan(c->query_time_limit_s)) continue;
    if (std::find(labels_seen.begin(), labels_seen.end(), c->method) != labels_seen.end()) continue;
    labels_seen.push_back(c->method);
    auto it = std::find_if(profiles.begin(), profiles.end(), [&](const TimeProfile& p) { return p.planner == c->name; });
    if (it == profiles.end()) {
      profiles.push_back({c->name, {}, 0});
      it = profiles.end() - 1;
    }
    it->budgets.push_back(pooled(c->method, scene_cells));
  }
  for (TimeProfile& p : profiles) {
    std::stable_sort(p.budgets.begin(), p.budgets.end(),
                     [](const BudgetPoint& a, const BudgetPoint& b) { return a.time_limit_s < b.time_limit_s; });
  }
  // One planner at one budget (or two labels at the same one) is no profile.
  std::erase_if(profiles, [](const TimeProfile& p) { return p.budgets.front().time_limit_s == p.budgets.back().time_limit_s; });
  for (TimeProfile& p : profiles) {
    double best = 0.0;
    for (const BudgetPoint& b : p.budgets) best = std::max(best, std::isnan(b.rate()) ? 0.0 : b.rate());
    // Rates are k/n: compared in points, with a margin for the rounding of 1/n sums.
    const auto on_plateau = [&](const BudgetPoint& b) { return 100.0 * b.rate() >= 100.0 * best - kPlateauPoints - 1e-9; };
    p.plateau = static_cast<std::size_t>(std::find_if(p.budgets.begin(), p.budgets.end(), on_plateau) - p.budgets.begin());
  }
  return profiles;
}

std::string time_profile_csv_header() {
  return "scene,planner,method,time_limit_s,queries,clean,clean_rate,ci95_low,ci95_high,mean_return,answer_s_median,"
         "answer_s_mean,plateau\n";
}

std::string time_profile_break_even_csv_header() {
  return "scene,learner,planner,plateau_method,plateau_time_limit_s,plateau_clean_rate,plateau_answer_s_median,"
         "plateau_answer_s_mean,learner_answer_s_mean,paid_s,break_even_queries\n";
}

std::string time_profile_section(const std::string& scene, const std::vector<const CellResult*>& scene_cells,
                                 std::string* csv, std::string* versus_csv) {
  const std::vector<TimeProfile> profiles = time_profiles(scene_cells);
  if (profiles.empty()) return "";
  std::vector<std::vector<std::string>> rows, versus_rows;
  for (const TimeProfile& p : profiles) {
    for (std::size_t i = 0; i < p.budgets.size(); ++i) {
      const BudgetPoint& b = p.budgets[i];
      const RateInterval ci = b.asked ? wilson_interval(b.clean, b.asked) : RateInterval{kNaN, kNaN};
      rows.push_back({p.planner, b.method + (i == p.plateau ? " (plateau)" : ""), duration(b.time_limit_s),
                      percent_with_interval(b), fixed(b.mean_return, 3), duration(b.answer_s_median), duration(b.answer_s_mean)});
      *csv += scene + "," + p.planner + "," + b.method + "," + csv_number(b.time_limit_s) + "," + std::to_string(b.asked) + "," +
              std::to_string(b.clean) + "," + csv_number(b.rate()) + "," + csv_number(ci.low) + "," + csv_number(ci.high) +
              "," + csv_number(b.mean_return) + "," + csv_number(b.answer_s_median) + "," + csv_number(b.answer_s_mean) +
              "," + (i == p.plateau ? "true" : "false") + "\n";
    }
  }
  for (const auto& [learner, cells] : learners_of(scene_cells)) {
    std::vector<double> paid, times;
    for (const CellResult* c : cells) {
      paid.push_back(c->compute_time_s());
      times.insert(times.end(), c->query_answer_s.begin(), c->query_answer_s.end());
    }
    const double paid_s = summarise(paid).mean;
    const double policy_s = summarise(times).mean;
    for (const TimeProfile& p : profiles) {
      const BudgetPoint& b = p.budgets[p.plateau];
      const double queries = break_even_queries(paid_s, b.answer_s_mean, policy_s);
      versus_rows.push_back({learner, p.planner, b.method + " (" + duration(b.time_limit_s) + ")", percent_with_interval(b),
                             duration(b.answer_s_median), duration(b.answer_s_mean), duration(policy_s), duration(paid_s),
                             break_even_text(queries)});
      *versus_csv += scene + "," + learner + "," + p.planner + "," + b.method + "," + csv_number(b.time_limit_s) + "," +
                     csv_number(b.rate()) + "," + csv_number(b.answer_s_median) + "," + csv_number(b.answer_s_mean) + "," +
                     csv_number(policy_s) + "," + csv_number(paid_s) + "," + break_even_csv(queries) + "\n";
    }
  }
  std::ostringstream md;
  md << "Time profiles: each planner given at several time limits on these queries, every seed pooled. Its *plateau* "
        "budget is the cheapest whose clean-landing rate is within "
     << fixed(kPlateauPoints, 0)
     << " percentage point of its best budget's.\n\n"
     << markdown_table({"planner", "budget", "time limit", "clean landings [95% CI]", "mean return", "time per query (median)",
                        "time per query (mean)"},
                       rows)
     << "\n";
  if (!versus_rows.empty()) {
    md << "Learners against each planner's plateau budget: break-even from the learner's mean paid time (training and "
          "every teacher second) and the mean times per query; the plateau's median time beside its mean.\n\n"
       << markdown_table({"learner", "planner", "plateau budget", "its clean landings [95% CI]", "its time (median)",
                          "its time (mean)", "learner's time (mean)", "learner's paid", "break-even [queries]"},
                         versus_rows)
       << "\n";
  }
  return md.str();
}

std::string time_profile_figure(const fs::path& out, const std::string& scene, const std::vector<const CellResult*>& scene_cells) {
  const std::vector<TimeProfile> profiles = time_profiles(scene_cells);
  if (profiles.empty()) return "";
  // One gnuplot data block per planner (index i), cheapest budget first.
  std::ostringstream data;
  data << "# per planner: time_limit_s answer_s_median answer_s_mean clean_percent ci95_low_percent ci95_high_percent mean_return\n";
  for (const TimeProfile& p : profiles) {
    data << "# " << p.planner << "\n";
    for (const BudgetPoint& b : p.budgets) {
      const RateInterval ci = b.asked ? wilson_interval(b.clean, b.asked) : RateInterval{0.0, 0.0};
      data << format_double(b.time_limit_s) << " " << format_double(b.answer_s_median) << " " << format_double(b.answer_s_mean)
           << " " << format_double(100.0 * (b.asked ? b.rate() : 0.0)) << " " << format_double(100.0 * ci.low) << " "
           << format_double(100.0 * ci.high) << " " << format_double(b.mean_return) << "\n";
    }
    data << "\n\n";
  }
  const fs::path figures = out / "figures";
  const fs::path file = figures / "data" / ("time_profile_" + scene + ".dat");
  write_file_atomically(file.string(), data.str());
  std::vector<std::string> rates, returns;
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    const std::string at = quoted(file.string()) + " index " + std::to_string(i);
    const std::string colour = " lc " + std::to_string(i + 1);
    rates.push_back(at + " using 2:4:5:6 with yerrorlines pt 7" + colour + " title " + quoted(profiles[i].planner + " (median)"));
    rates.push_back(at + " using 3:4 with linespoints dt 2 pt 6" + colour + " title " + quoted(profiles[i].planner + " (mean)"));
    returns.push_back(at + " using 2:7 with linespoints pt 7" + colour + " title " + quoted(profiles[i].planner + " (median)"));
    returns.push_back(at + " using 3:7 with linespoints dt 2 pt 6" + colour + " title " + quoted(profiles[i].planner + " (mean)"));
  }
  std::ostringstream plot;
  plot << "set multiplot layout 1,2 title " << quoted("Time profiles, " + scene + ": planners at several time limits") << "\n"
       << "set grid\nset logscale x\nset format x '10^{%L}'\nset xlabel 'time per query [s]'\nset key bottom right font ',9'\n"
       << "set title 'clean landings, 95% Wilson interval'\nset ylabel 'queries [%]'\nset yrange [0:105]\n"
       << plot_command(rates) << "set title 'mean return'\nset ylabel 'return'\nset yrange [*:*]\n"
       << plot_command(returns) << "unset multiplot\n";
  const std::string name = "time_profile_" + scene;
  render(figures, name, "1000,460", plot.str());
  return name;
}

}  // namespace uavbench::report
