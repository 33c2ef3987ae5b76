#include "uavbench/eval/suite/cell_steps.hpp"

#include <string>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

namespace {

struct ArgvOf {
  const std::string& program;

  std::vector<std::string> operator()(const TrainStep& s) const {
    const bool steps = s.steps > 0;  // a MuJoCo task's budget
    std::vector<std::string> argv = {program,  "train", "--agent", s.agent, "--scene", s.scene,
                                     steps ? "--steps" : "--episodes",
                                     steps ? std::to_string(s.steps) : std::to_string(s.episodes),
                                     "--seed", std::to_string(s.seed),
                                     s.resume ? "--resume" : "--out", kTrainStep, "--quiet", "--threads", "1"};
    // A resumed training run keeps the settings it started with.
    if (!s.resume) add_settings(s.settings, &argv);
    if (!s.resume) {
      for (const std::string& spec : s.demonstrations) argv.insert(argv.end(), {"--demonstrations", spec});
    }
    return argv;
  }

  std::vector<std::string> operator()(const PlanStep& s) const {
    std::vector<std::string> argv = {program, "plan", "--planner", s.planner, "--scene", s.scene,
                                     "--time-limit", format_double(s.time_limit_s), "--seed", std::to_string(s.seed),
                                     "--out", kPlanStep};
    add_settings(s.settings, &argv);
    return argv;
  }

  std::vector<std::string> operator()(const EvalStep& s) const {
    std::vector<std::string> argv = {program, "eval"};
    if (s.policy) {
      argv.insert(argv.end(), {"--policy", kTrainStep});
    } else {
      argv.insert(argv.end(), {"--path", kPlanPathFile.in_cell_text()});
    }
    argv.insert(argv.end(), {"--scene", s.scene, "--out", kEvalStep});
    if (!s.vehicle_file.empty()) argv.insert(argv.end(), {"--vehicle", s.vehicle_file});
    return argv;
  }

  std::vector<std::string> operator()(const QueriesStep& s) const {
    std::vector<std::string> argv;
    if (s.policy) {
      argv = {program, "eval", "--policy", kTrainStep, "--scene", s.scene};
    } else {
      argv = {program, "plan", "--planner", s.planner.planner, "--scene", s.scene,
              "--time-limit", format_double(s.planner.time_limit_s), "--seed", std::to_string(s.planner.seed)};
      add_settings(s.planner.settings, &argv);
    }
    argv.insert(argv.end(), {"--queries", s.query_file, "--out", queries_step_files(s.file_number, !s.fallback.empty()).step});
    if (!s.fallback.empty()) argv.insert(argv.end(), {"--fallback", s.fallback});
    if (!s.vehicle_file.empty()) argv.insert(argv.end(), {"--vehicle", s.vehicle_file});
    return argv;
  }

  static void add_settings(const std::vector<std::string>& settings, std::vector<std::string>* argv) {
    for (const std::string& setting : settings) {
      argv->push_back("--set");
      argv->push_back(setting);
    }
  }
};

}  // namespace

std::vector<std::string> step_argv(const std::string& program, const CellStep& step) {
  return std::visit(ArgvOf{program}, step.command);
}

std::optional<CellConfig> config_from_recorded_steps(const CellRecord& cell) {
  if (cell.resumed_training || cell.steps.empty()) return std::nullopt;
  const std::vector<std::string>& argv = cell.steps.front().argv;
  CellConfig config;
  for (std::size_t i = 1; i + 1 < argv.size(); ++i) {
    if (argv[i] == "--agent" || argv[i] == "--planner") config.name = argv[i + 1];
    if (argv[i] == "--episodes") config.episodes = std::stoi(argv[i + 1]);
    if (argv[i] == "--steps") config.steps = std::stoull(argv[i + 1]);
    if (argv[i] == "--time-limit") config.time_limit_s = std::stod(argv[i + 1]);
    if (argv[i] == "--set") config.settings.push_back(argv[i + 1]);
    if (argv[i] == "--demonstrations") config.demonstrations.push_back(argv[i + 1]);
  }
  return config;
}

}  // namespace uavbench
