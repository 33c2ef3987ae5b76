#include "uavbench/planners/plan_bench.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <ompl/config.h>

#include "uavbench/env/collision_world.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"

namespace uavbench {

namespace {

struct Assignment {
  std::string planner;  // empty: every planner that declares the key
  std::string key;
  std::string value;
};

Assignment parse_assignment(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) throw InputError("--set '" + text + "': expected key=value or planner:key=value");
  Assignment a;
  std::string target = text.substr(0, equals);
  a.value = text.substr(equals + 1);
  const std::size_t colon = target.find(':');
  if (colon != std::string::npos) {
    a.planner = target.substr(0, colon);
    target = target.substr(colon + 1);
  }
  a.key = target;
  return a;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "UNKNOWN";
  return name;
}

// The CPU model, as Benchmark's machine info does.
std::string cpu_info() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line + "\n";
  }
  return "unknown CPU\n";
}

// OMPL writes numbers with default stream precision; we keep all digits.
std::string log_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return "inf";
  return format_double(value);
}

// Index in OMPL's PlannerStatus enum (the "status" ENUM of the log).
int ompl_status_index(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExactSolution: return 6;        // EXACT_SOLUTION
    case PlanStatus::kApproximateSolution: return 5;  // APPROXIMATE_SOLUTION
    case PlanStatus::kTimeout: return 4;              // TIMEOUT
    case PlanStatus::kInvalidProblem: return 1;       // INVALID_START
  }
  return 0;
}

double mean_clearance(const Scene& scene, const Path& path) {
  if (path.empty()) return std::numeric_limits<double>::quiet_NaN();
  const CollisionWorld world(scene);
  double sum = 0.0;
  for (const PathSample& sample : path.samples) sum += world.clearance(sample.state);
  return sum / static_cast<double>(path.size());
}

}  // namespace

std::unique_ptr<Planner> make_configured_planner(const std::string& name, const std::vector<std::string>& settings) {
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(name).make();
  for (const std::string& text : settings) {
    const Assignment a = parse_assignment(text);
    if (!a.planner.empty() && a.planner != name) continue;
    if (a.planner.empty() && !planner->settings().has(a.key)) continue;
    planner->settings().set(a.key, a.value, name);
  }
  return planner;
}

PlanBenchResult run_plan_bench(const PlanBenchConfig& config, const std::function<void(const PlanBenchRun&)>& on_run) {
  // Refuse settings that no planner of the list has before planning at all.
  for (const std::string& text : config.settings) {
    const Assignment a = parse_assignment(text);
    bool used = false;
    for (const std::string& name : config.planners) {
      if (!a.planner.empty() && a.planner != name) continue;
      used = used || PlannerRegistry::instance().find(name).make()->settings().has(a.key);
    }
    if (!used) throw InputError("--set '" + text + "': no planner of the list has a setting '" + a.key + "'");
  }
  for (const std::string& name : config.planners) make_configured_planner(name, config.settings);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point begin = Clock::now();
  PlanBenchResult result;
  result.start_time = utc_now();
  for (const std::string& name : config.planners) {
    result.planner_settings.push_back(make_configured_planner(name, config.settings)->settings().values());
    for (int i = 0; i < config.runs; ++i) {
      // A fresh planner per run: no state carries over between seeds.
      std::unique_ptr<Planner> planner = make_configured_planner(name, config.settings);
      PlanBenchRun run;
      run.planner = name;
      run.seed = config.seed + static_cast<std::uint64_t>(i);
      run.result = planner->plan(config.scene, PlanBudget{config.time_limit_s}, run.seed);
      if (!run.result.path.empty()) run.flight = replay(config.scene, run.result.path);
      run.mean_clearance = mean_clearance(config.scene, run.result.path);
      if (on_run) on_run(run);
      result.runs.push_back(std::move(run));
    }
  }
  result.total_time_s = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

std::string ompl_benchmark_log(const PlanBenchConfig& config, const PlanBenchResult& result) {
  std::ostringstream out;
  // Debian defines OMPL_VERSION as "": the numbers are in the parts.
  out << "OMPL version " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.' << OMPL_PATCH_VERSION << '\n';
  out << "Experiment uavbench-" << config.scene.name << '\n';
  out << "1 experiment properties\n";
  out << "scene TEXT = " << config.scene.name << '\n';
  out << "Running on " << host_name() << '\n';
  out << "Starting at " << result.start_time << '\n';
  out << "<<<|\n" << scene_to_yaml(config.scene) << "|>>>\n";
  out << "<<<|\n" << cpu_info() << "|>>>\n";
  out << config.seed << " is the random seed\n";
  out << config.time_limit_s << " seconds per run\n";
  out << 0 << " MB per run\n";
  out << config.runs << " runs per planner\n";
  out << result.total_time_s << " seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|"
         "Exact solution|Crash|Abort|Infeasible\n";
  out << config.planners.size() << " planners\n";

  for (std::size_t p = 0; p < config.planners.size(); ++p) {
    const std::string& name = config.planners[p];
    out << name << '\n';
    const auto& settings = result.planner_settings[p];
    out << settings.size() << " common properties\n";
    for (const auto& [key, value] : settings) out << key << " = " << value << '\n';

    std::vector<const PlanBenchRun*> runs;
    std::set<std::string> statistic_names;
    for (const PlanBenchRun& run : result.runs) {
      if (run.planner != name) continue;
      runs.push_back(&run);
      for (const auto& entry : run.result.statistics) statistic_names.insert(entry.first);
    }

    // Fixed properties first (OMPL's names), then ours, then the planner's counters.
    using Getter = std::function<std::string(const PlanBenchRun&)>;
    std::vector<std::pair<std::string, Getter>> properties;
    auto boolean = [](bool b) { return std::string(b ? "1" : "0"); };
    auto scored = [](const PlanBenchRun& r) { return !r.result.path.empty(); };
    properties.push_back({"time REAL", [](const PlanBenchRun& r) { return log_number(r.result.planning_time_s); }});
    properties.push_back({"solved BOOLEAN", [=](const PlanBenchRun& r) {
                            return boolean(r.result.status == PlanStatus::kExactSolution);
                          }});
    properties.push_back({"approximate solution BOOLEAN", [=](const PlanBenchRun& r) {
                            return boolean(r.result.status == PlanStatus::kApproximateSolution);
                          }});
    properties.push_back(
        {"status ENUM", [](const PlanBenchRun& r) { return std::to_string(ompl_status_index(r.result.status)); }});
    properties.push_back({"solution length REAL", [=](const PlanBenchRun& r) {
                            return scored(r) ? log_number(r.flight.steps * config.scene.kinematics.dt) : "";
                          }});
    properties.push_back({"solution clearance REAL", [=](const PlanBenchRun& r) {
                            return scored(r) ? log_number(r.mean_clearance) : "";
                          }});
    properties.push_back({"time to first solution REAL", [](const PlanBenchRun& r) {
                            return r.result.time_to_first_solution_s >= 0.0
                                       ? log_number(r.result.time_to_first_solution_s)
                                       : std::string();
                          }});
    // Not "seed": Planner Arena joins runs with experiments, whose own
    // column of that name is the experiment's seed.
    properties.push_back({"run seed INTEGER", [](const PlanBenchRun& r) { return std::to_string(r.seed); }});
    properties.push_back(
        {"return REAL", [=](const PlanBenchRun& r) { return scored(r) ? log_number(r.flight.total_return) : ""; }});
    properties.push_back(
        {"success BOOLEAN", [=](const PlanBenchRun& r) { return scored(r) ? boolean(r.flight.success) : "0"; }});
    properties.push_back(
        {"collided BOOLEAN", [=](const PlanBenchRun& r) { return scored(r) ? boolean(r.flight.collided) : ""; }});
    properties.push_back({"min clearance REAL", [=](const PlanBenchRun& r) {
                            return scored(r) ? log_number(r.flight.min_clearance) : "";
                          }});
    for (const std::string& statistic : statistic_names) {
      properties.push_back({statistic + " REAL", [statistic](const PlanBenchRun& r) {
                              const auto it = r.result.statistics.find(statistic);
                              return it == r.result.statistics.end() ? std::string() : log_number(it->second);
                            }});
    }

    out << properties.size() << " properties for each run\n";
    for (const auto& property : properties) out << property.first << '\n';
    out << runs.size() << " runs\n";
    for (const PlanBenchRun* run : runs) {
      for (const auto& property : properties) out << property.second(*run) << "; ";
      out << '\n';
    }
    out << ".\n";
  }
  return out.str();
}

std::string plan_bench_csv(const PlanBenchResult& result) {
  std::string text =
      "planner,seed,status,planning_time_s,time_to_first_solution_s,time_to_best_solution_s,return,success,collided,"
      "min_clearance,steps,planned_vs_flown_difference,tracking_max_deviation_m\n";
  auto statistic = [](const PlanBenchRun& run, const std::string& key) {
    const auto it = run.result.statistics.find(key);
    return it == run.result.statistics.end() ? std::string() : log_number(it->second);
  };
  for (const PlanBenchRun& run : result.runs) {
    const bool scored = !run.result.path.empty();
    text += run.planner + "," + std::to_string(run.seed) + "," + to_string(run.result.status) + ",";
    text += log_number(run.result.planning_time_s) + ",";
    text += (run.result.time_to_first_solution_s >= 0.0 ? log_number(run.result.time_to_first_solution_s) : "") + ",";
    text += statistic(run, "time_to_best_solution_s") + ",";
    text += (scored ? log_number(run.flight.total_return) : "") + ",";
    text += std::string(scored && run.flight.success ? "1" : "0") + ",";
    text += (scored ? std::string(run.flight.collided ? "1" : "0") : "") + ",";
    text += (scored ? log_number(run.flight.min_clearance) : "") + ",";
    text += (scored ? std::to_string(run.flight.steps) : "") + ",";
    text += statistic(run, "planned_vs_flown_difference") + ",";
    text += statistic(run, "tracking_max_deviation_m") + "\n";
  }
  return text;
}

}  // namespace uavbench
