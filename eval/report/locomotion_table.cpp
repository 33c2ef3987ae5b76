#include "uavbench/eval/report/locomotion_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <unistd.h>

#include "uavbench/eval/report/locomotion_reference.hpp"
#include "uavbench/eval/report/report_statistics.hpp"
#include "uavbench/eval/report/tables.hpp"

namespace uavbench::report {

namespace {

using Cells = std::vector<const CellResult*>;

// The cells of one method on one MuJoCo task, over its seeds.
struct Group {
  std::string scene;
  std::string method;
  Cells cells;
  const LocomotionCellResult& first() const { return *cells.front()->locomotion; }
  const std::string& agent() const { return cells.front()->name; }
};

// In the order of the cells (the suite file's: scene, then method).
std::vector<Group> groups_of(const std::vector<CellResult>& results) {
  std::vector<Group> groups;
  for (const CellResult& r : results) {
    if (!r.locomotion) continue;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.scene == r.scene && g.method == r.method; });
    if (it == groups.end()) {
      groups.push_back({r.scene, r.method, {}});
      it = groups.end() - 1;
    }
    it->cells.push_back(&r);
  }
  return groups;
}

std::vector<double> collect(const Cells& cells, double (*field)(const LocomotionCellResult&)) {
  std::vector<double> values;
  for (const CellResult* c : cells) values.push_back(field(*c->locomotion));
  return values;
}

// The mean and the extremes of the measured values.
struct Spread {
  Summary summary;
  double min = CellResult::kMissing;
  double max = CellResult::kMissing;
};

Spread spread(const std::vector<double>& values) {
  Spread s;
  s.summary = summarise(values);
  for (double v : values) {
    if (std::isnan(v)) continue;
    s.min = std::isnan(s.min) ? v : std::min(s.min, v);
    s.max = std::isnan(s.max) ? v : std::max(s.max, v);
  }
  return s;
}

// "mean [min, max]" over seeds, the range only for more than one; "(n of
// N)" when only n of the N seeds have a value (a run that never evaluated).
std::string mean_and_range(const Spread& s, std::size_t cells, int decimals) {
  if (s.summary.n == 0) return "–";
  std::string text = fixed(s.summary.mean, decimals);
  if (s.summary.n > 1) text += " [" + fixed(s.min, decimals) + ", " + fixed(s.max, decimals) + "]";
  if (static_cast<std::size_t>(s.summary.n) < cells) text += " (" + std::to_string(s.summary.n) + " of " + std::to_string(cells) + ")";
  return text;
}

std::string csv_std(const Summary& s) { return s.n > 1 ? csv_number(s.std) : ""; }

// Steps run: "600", or "580–620" when the seeds differ.
std::pair<std::uint64_t, std::uint64_t> steps_range(const Cells& cells) {
  std::uint64_t low = cells.front()->locomotion->steps_done, high = low;
  for (const CellResult* c : cells) {
    low = std::min(low, c->locomotion->steps_done);
    high = std::max(high, c->locomotion->steps_done);
  }
  return {low, high};
}

std::string steps_text(const Cells& cells) {
  const auto [low, high] = steps_range(cells);
  return low == high ? std::to_string(low) : std::to_string(low) + "–" + std::to_string(high);
}

// Which zoo number an agent is measured against: its own algorithm where
// the zoo has it, else SAC (DDPG, SACHER, DDPG+HER), and the label that says so.
struct AnchorChoice {
  double value;
  std::string algorithm;  // "sac" or "td3"
};
std::optional<AnchorChoice> anchor_for(const std::string& agent, const std::string& task) {
  const std::optional<ZooAnchor> zoo = zoo_anchor(task);
  if (!zoo) return std::nullopt;
  if (agent == "td3") return AnchorChoice{zoo->td3, "td3"};
  return AnchorChoice{zoo->sac, "sac"};
}

// The step of the evaluation that gives the run's final return. A run ends
// with the episode its last step falls in, so steps run can pass the budget
// by part of an episode while the final evaluation stands at the budget.
std::uint64_t final_evaluation_steps(const LocomotionCellResult& l) {
  return l.evaluations.empty() ? l.steps_done : l.evaluations.back().env_steps;
}

double final_return(const LocomotionCellResult& l) { return l.final_return; }
double final_return_std(const LocomotionCellResult& l) { return l.final_return_std; }
double best_return(const LocomotionCellResult& l) { return l.best_return; }
double final_mean_steps(const LocomotionCellResult& l) { return l.final_mean_steps(); }
double velocity_error(const LocomotionCellResult& l) { return l.final_velocity_error; }
double hours(const LocomotionCellResult& l) { return l.wall_s / 3600.0; }
double steps_per_s(const LocomotionCellResult& l) { return static_cast<double>(l.steps_done) / l.wall_s; }
double update_ms(const LocomotionCellResult& l) { return l.updates > 0 ? l.update_ms : CellResult::kMissing; }
double updates(const LocomotionCellResult& l) { return static_cast<double>(l.updates); }
double mujoco_share(const LocomotionCellResult& l) { return l.env_s / l.wall_s; }

// "this machine" when the cells ran on the report's host (or do not say
// where they ran), else the hosts they ran on.
std::string machine_of(const Cells& cells, const ReportMachine& machine) {
  std::set<std::string> hosts;
  for (const CellResult* c : cells) {
    if (!c->host.empty() && c->host != machine.host) hosts.insert(c->host);
  }
  if (hosts.empty()) return "this machine";
  std::string joined;
  for (const std::string& h : hosts) joined += (joined.empty() ? "" : " ") + h;
  return joined;
}

std::string returns_table(const std::vector<Group>& groups, bool* off_budget) {
  std::vector<std::vector<std::string>> rows;
  for (const Group& g : groups) {
    if (g.first().velocity_goal) continue;
    const Spread ret = spread(collect(g.cells, final_return));
    const Spread best = spread(collect(g.cells, best_return));
    const std::optional<ZooAnchor> zoo = zoo_anchor(g.first().task);
    const std::optional<AnchorChoice> anchor = anchor_for(g.agent(), g.first().task);
    std::string percent = "–";
    if (anchor && ret.summary.n > 0) {
      percent = fixed(100.0 * ret.summary.mean / anchor->value, 0) + " %" +
                (anchor->algorithm == "sac" && g.agent() != "sac" ? " of SAC" : "");
    }
    for (const CellResult* c : g.cells) {
      *off_budget = *off_budget || final_evaluation_steps(*c->locomotion) != static_cast<std::uint64_t>(kZooSteps);
    }
    rows.push_back({g.scene, g.method, std::to_string(g.cells.size()), steps_text(g.cells),
                    mean_and_range(ret, g.cells.size(), 1),
                    mean_and_range(spread(collect(g.cells, final_mean_steps)), g.cells.size(), 0),
                    mean_and_range(best, g.cells.size(), 1), zoo ? fixed(zoo->sac, 0) : "–", zoo ? fixed(zoo->td3, 0) : "–", percent});
  }
  if (rows.empty()) return "";
  return markdown_table({"task", "method", "seeds", "steps run", "final return", "final episode length",
                         "best evaluation", "SB3 zoo SAC (1 M)",
                         "SB3 zoo TD3 (1 M)", "% of zoo"},
                        rows);
}

std::string velocity_table(const std::vector<Group>& groups) {
  std::vector<std::vector<std::string>> rows;
  for (const Group& g : groups) {
    if (!g.first().velocity_goal) continue;
    rows.push_back({g.scene, g.method, std::to_string(g.cells.size()), steps_text(g.cells),
                    mean_and_range(spread(collect(g.cells, velocity_error)), g.cells.size(), 3),
                    mean_and_range(spread(collect(g.cells, final_mean_steps)), g.cells.size(), 0),
                    mean_and_range(spread(collect(g.cells, final_return)), g.cells.size(), 1),
                    mean_and_range(spread(collect(g.cells, best_return)), g.cells.size(), 1)});
  }
  if (rows.empty()) return "";
  return markdown_table({"task", "method", "seeds", "steps run", "final mean \\|v − v*\\| [m/s]",
                         "final episode length", "final return", "best evaluation"},
                        rows);
}

std::string time_table(const std::vector<Group>& groups, const ReportMachine& machine) {
  std::vector<std::vector<std::string>> rows;
  for (const Group& g : groups) {
    const std::optional<double> paper = paper_locomotion_hours(g.agent(), g.first().task);
    rows.push_back({g.scene, g.method, std::to_string(g.cells.size()), steps_text(g.cells),
                    mean_and_range(spread(collect(g.cells, hours)), g.cells.size(), 3),
                    plus_minus_of(summarise(collect(g.cells, steps_per_s)), g.cells.size(), 0),
                    plus_minus_of(summarise(collect(g.cells, update_ms)), g.cells.size(), 2),
                    fixed(100.0 * summarise(collect(g.cells, mujoco_share)).mean, 0), machine_of(g.cells, machine),
                    paper ? fixed(*paper, 2) : "–"});
  }
  return markdown_table({"task", "method", "seeds", "steps run", "hours per run", "env steps/s", "update [ms]",
                         "in MuJoCo [%]", "machine", "paper, Table III [h]"},
                        rows);
}

void write_csv(const std::vector<Group>& groups, std::string* csv) {
  *csv = "scene,task,velocity_goal,method,agent,seeds,steps_min,steps_max,final_return_mean,final_return_std,"
         "final_return_min,final_return_max,final_eval_std_mean,best_return_mean,best_return_min,best_return_max,"
         "velocity_error_mean,velocity_error_min,velocity_error_max,zoo_sac_1m,zoo_td3_1m,percent_of_zoo,"
         "percent_of,final_episode_steps_mean\n";
  for (const Group& g : groups) {
    const LocomotionCellResult& l = g.first();
    const Spread ret = spread(collect(g.cells, final_return));
    const Spread best = spread(collect(g.cells, best_return));
    const Spread error = spread(collect(g.cells, velocity_error));
    const auto [low, high] = steps_range(g.cells);
    // The zoo's tasks have no velocity goal: no anchor for the variant.
    const std::optional<ZooAnchor> zoo = l.velocity_goal ? std::nullopt : zoo_anchor(l.task);
    const std::optional<AnchorChoice> anchor = l.velocity_goal ? std::nullopt : anchor_for(g.agent(), l.task);
    const double percent = anchor && ret.summary.n > 0 ? 100.0 * ret.summary.mean / anchor->value : CellResult::kMissing;
    *csv += g.scene + "," + l.task + "," + (l.velocity_goal ? "1" : "0") + "," + g.method + "," + g.agent() + "," +
            std::to_string(g.cells.size()) + "," + std::to_string(low) + "," + std::to_string(high) + "," +
            csv_number(ret.summary.mean) + "," + csv_std(ret.summary) + "," + csv_number(ret.min) + "," +
            csv_number(ret.max) + "," + csv_number(summarise(collect(g.cells, final_return_std)).mean) + "," +
            csv_number(best.summary.mean) + "," + csv_number(best.min) + "," + csv_number(best.max) + "," +
            csv_number(error.summary.mean) + "," + csv_number(error.min) + "," + csv_number(error.max) + "," +
            (zoo ? csv_number(zoo->sac) : "") + "," + (zoo ? csv_number(zoo->td3) : "") + "," + csv_number(percent) +
            "," + (anchor ? anchor->algorithm : "") + "," +
            csv_number(summarise(collect(g.cells, final_mean_steps)).mean) + "\n";
  }
}

void write_time_csv(const std::vector<Group>& groups, const ReportMachine& machine, std::string* csv) {
  *csv = "scene,task,velocity_goal,method,agent,seeds,steps_mean,hours_mean,hours_min,hours_max,env_steps_per_s_mean,"
         "updates_mean,update_ms_mean,mujoco_share_mean,machine,paper_hours\n";
  for (const Group& g : groups) {
    const LocomotionCellResult& l = g.first();
    std::vector<double> steps;
    for (const CellResult* c : g.cells) steps.push_back(static_cast<double>(c->locomotion->steps_done));
    const Spread h = spread(collect(g.cells, hours));
    const std::optional<double> paper = paper_locomotion_hours(g.agent(), l.task);
    *csv += g.scene + "," + l.task + "," + (l.velocity_goal ? "1" : "0") + "," + g.method + "," + g.agent() + "," +
            std::to_string(g.cells.size()) + "," + csv_number(summarise(steps).mean) + "," +
            csv_number(h.summary.mean) + "," + csv_number(h.min) + "," + csv_number(h.max) + "," +
            csv_number(summarise(collect(g.cells, steps_per_s)).mean) + "," +
            csv_number(summarise(collect(g.cells, updates)).mean) + "," +
            csv_number(summarise(collect(g.cells, update_ms)).mean) + "," +
            csv_number(summarise(collect(g.cells, mujoco_share)).mean) + "," + machine_of(g.cells, machine) + "," +
            (paper ? csv_number(*paper) : "") + "\n";
  }
}

}  // namespace

ReportMachine this_machine() {
  ReportMachine machine;
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) == 0) machine.host = host;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) machine.cpu = line.substr(line.find_first_not_of(" \t", colon + 1));
    break;
  }
  return machine;
}

std::string locomotion_section(const std::vector<CellResult>& cells, const ReportMachine& machine, std::string* csv,
                               std::string* time_csv) {
  const std::vector<Group> groups = groups_of(cells);
  csv->clear();
  time_csv->clear();
  if (groups.empty()) return "";
  write_csv(groups, csv);
  write_time_csv(groups, machine, time_csv);
  std::ostringstream md;
  md << "## MuJoCo locomotion\n\n"
        "Learners on the MuJoCo tasks (docs/mujoco.md), which have no path to replay or fly: each cell is its "
        "training run. A run's final return is the mean return of its last periodic evaluation (deterministic "
        "episodes from the same starts every time) at the steps it ran; the best evaluation is its best such mean. "
        "Over seeds: the mean, and [min, max] for more than one. Every number is in `tables/locomotion.csv` and "
        "`tables/locomotion_time.csv`.\n\n";
  bool off_budget = false;
  if (const std::string table = returns_table(groups, &off_budget); !table.empty()) {
    md << "### Returns beside the Stable-Baselines3 zoo\n\n"
          "The SB3 zoo's numbers are one trained agent each at 1 M environment steps on Gymnasium's -v3 tasks (the "
          "mean return of its deterministic policy; ours follow -v4, whose models and rewards are -v3's on the newer "
          "MuJoCo bindings). \"% of zoo\" is our final return as a share of the zoo's number for the same algorithm "
          "(SAC, TD3), or of the zoo's SAC for an agent the zoo does not have (DDPG, SACHER: \"of SAC\"; on a task "
          "without a goal SACHER trains as SAC). \"Final episode length\" is the mean length of the final "
          "evaluation's episodes: below the time limit (1000 steps unless a run sets max_episode_steps), some of "
          "them ended by the task (a fall of Hopper, Walker2d or Ant) and lost the rest of the episode's reward.";
    if (off_budget) {
      md << " Not every final evaluation is at the zoo's 1 M steps, so the share is not at equal budgets.";
    } else {
      md << " Every final evaluation is at the zoo's 1 M steps (a run ends with the episode its last step falls in, "
            "so its steps run can pass 1 M by part of an episode).";
    }
    md << "\n\n" << table << "\n";
  }
  if (const std::string table = velocity_table(groups); !table.empty()) {
    md << "### Velocity goals\n\n"
          "The -velocity variants (a target forward velocity v* per episode, docs/mujoco.md, \"Velocity goals\"): "
          "|v − v*| averaged over every step of the final evaluation's episodes, whose targets are spread evenly "
          "over the task's range. An episode that falls early adds few steps to that mean however far it was from "
          "its target, so read it beside the final episode length: below the time limit, some targets ended in a "
          "fall (`uavbench eval --policy DIR` lists them by target). The zoo and the paper have no such tasks.\n\n"
       << table << "\n";
  }
  md << "### Learning time beside the paper's Table III\n\n"
        "Hours are the training wall time of a run (every session of a resumed one); env steps/s are environment "
        "steps, each followed by one gradient step after the warm-up, per second of it; \"in MuJoCo\" is its share "
        "in the physics steps. The paper's times are for -v2 tasks trained for 10,000 episodes of up to 1,000 steps "
        "(up to 10 M steps) in Python 3.6 on an Intel Core i9-10900X; ours for the steps run, one math thread per "
        "run, in C++. The paper ran the standard tasks: beside a -velocity variant its time is only a scale.\n\n"
     << time_table(groups, machine) << "\n"
     << "\"this machine\" is where this report was made, " << (machine.host.empty() ? "its host" : machine.host) << ": "
     << (machine.cpu.empty() ? "its processor is unknown" : machine.cpu + " (from /proc/cpuinfo)")
     << "; run.json does not record the processor a run had, and cell.json records its host.\n\n";
  return md.str();
}

}  // namespace uavbench::report
