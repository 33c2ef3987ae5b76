#pragma once

// The steps of a suite cell (docs/suites.md): what each runs, with which
// fields, turned into a `uavbench` command line in one place. A cell's
// cell.json records those command lines, so that any cell can be rerun by
// hand.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "uavbench/core/cell_files.hpp"

namespace uavbench {

// `uavbench train`, into the cell's train/: `--episodes` on a UAV scene,
// `--steps` on a MuJoCo task (docs/mujoco.md).
struct TrainStep {
  std::string agent;
  std::string scene;  // as load_scene() takes it, or mujoco:TASK[-velocity]
  int episodes = 0;   // UAV scenes
  std::uint64_t seed = 0;
  bool resume = false;  // continue the checkpoint a stopped suite left (keeps its settings)
  std::vector<std::string> settings;  // "key=value"
  std::vector<std::string> demonstrations;  // --demonstrations specs (kept by a resumed run)
  std::uint64_t steps = 0;  // MuJoCo tasks: environment steps, given in place of episodes when > 0
};

// `uavbench plan`, into the cell's plan/.
struct PlanStep {
  std::string planner;
  std::string scene;
  double time_limit_s = 0.0;
  std::uint64_t seed = 0;
  std::vector<std::string> settings;
};

// `uavbench eval` of the trained policy (train/) or the planned path
// (plan/path.csv), into the cell's eval/.
struct EvalStep {
  bool policy = true;  // false: the planner's path
  std::string scene;
  std::string vehicle_file;  // "" = the vehicle defaults
};

// Every query of a query file answered by the trained policy (`eval
// --policy train --queries`) or by the planner (`plan --queries`), into the
// cell's queries/; with a fallback, the policy and its planner (`eval
// --policy train --queries --fallback`), into queries-fallback/. The
// scene's further query files go to queries-K/ and queries-K-fallback/.
struct QueriesStep {
  bool policy = true;  // false: the planner
  std::string scene;
  std::string query_file;
  std::string vehicle_file;
  PlanStep planner;  // the planner's step, when not a policy
  // A policy's `--fallback TEACHER`, into the cell's queries-fallback/; "" = none.
  std::string fallback;
  std::size_t file_number = 1;  // which of the scene's query files: 1 is queries/, K > 1 queries-K/
};

struct CellStep {
  std::string name;  // "train", "plan", "eval", "queries", "queries-fallback", "queries-2", ...: also its log file's name
  std::variant<TrainStep, PlanStep, EvalStep, QueriesStep> command;
  std::string required_output;  // relative to the cell; checked after the step
  // A further query file's step: the digest of that file, recorded with
  // the step in cell.json (the cell's own digest covers the first file only).
  std::optional<std::string> inputs_digest{};
};

// The command line of `step` run by `program` (the uavbench executable).
std::vector<std::string> step_argv(const std::string& program, const CellStep& step);

// The configuration read back from the first step of a cell written before
// config.json existed; nullopt when that cannot be known (no steps, or a
// resumed training, whose command line has no settings).
std::optional<CellConfig> config_from_recorded_steps(const CellRecord& cell);

}  // namespace uavbench
