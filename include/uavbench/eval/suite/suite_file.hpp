#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace uavbench {

// One method of a suite: a learner (trained for `episodes` on UAV scenes
// and for `steps` on MuJoCo tasks) or a planner (given `time_limit_s`), with
// settings passed on as `--set key=value`.
struct SuiteMethod {
  enum class Kind { kLearner, kPlanner };
  Kind kind = Kind::kLearner;
  std::string label;     // unique within the suite; default: the agent or planner name
  std::string name;      // registered agent or planner name
  int episodes = 0;      // learners on UAV scenes; 0 when it meets none
  std::uint64_t steps = 0;  // learners on MuJoCo scenes: environment steps; 0 when it meets none
  double time_limit_s = 0.0;  // planners
  std::vector<std::string> settings;  // "key=value"
  // Learners: --demonstrations specs (planner:NAME[:SECONDS][:KEY=VALUE]... or a path CSV,
  // made absolute relative to the suite file).
  std::vector<std::string> demonstrations;
  // The suite's seeds this method runs on; empty: all of them. A planner
  // that barely depends on its seed need not repeat a costly run.
  std::vector<std::uint64_t> seeds;
  // The suite's scenes this method runs on; empty: all of them (planners
  // leave out the MuJoCo tasks, which they cannot run). Lets a learner with
  // settings of one training loop stay off the scenes of the other.
  std::vector<std::string> scenes;
  // Learners: `fallback: TEACHER`, the planner (or chain A+B) that answers
  // a query where the policy's flight does not land clean; its cells run a
  // second query step (`eval --queries --fallback`, into queries-fallback/).
  // "" = none. Only on scenes with a query file.
  std::string fallback;
};

// Methods x scenes x seeds, read from a suite YAML file:
//
//   name: smoke
//   scenes: [env1, env2]
//   seeds: [1, 2]
//   learners:
//     - {agent: sacher, episodes: 20, set: {warmup_steps: 200}}
//     - {agent: sacher, episodes: 20, demonstrations: [planner:nlopt-slsqp]}
//       (default label: sacher+nlopt-slsqp)
//     - {agent: sacher, episodes: 20, fallback: ompl-sst:1}   # scenes with queries only
//   planners:
//     - {planner: sst, time_limit: 1}
//     - {planner: nlopt-slsqp, time_limit: 10, seeds: [1]}   # some of the seeds only
//   eval: {vehicle: vehicle.yaml}   # optional
//   queries: {env1-random: queries/env1-random.csv}   # optional, per scene
//   queries: {env2-random: [queries/a.csv, queries/b.csv]}   # or several files
//
// A scene with a query file gets one more step per cell: every method
// answers each query (`eval --policy --queries`, `plan --queries`), and the
// report adds its generalisation table (docs/generalisation.md). Each
// further file K of a list adds one step more (queries-K/) and a table of
// its own; the first file is answered as a single one is.
//
// Scenes may also be MuJoCo locomotion tasks, `mujoco:TASK[-velocity]`
// (docs/mujoco.md): learners train there for `steps` (environment steps),
// with no eval step; planners have no cells there; queries and
// demonstrations are refused on them (docs/suites.md). Which method runs
// which kind of scene is its registry entry's to say
// (eval/suite/method_environment.hpp).
//
//   scenes: [env1, mujoco:hopper]
//   learners:
//     - {agent: sac, episodes: 20, steps: 100000}     # both kinds of scene
//     - {agent: td3, steps: 100000, scenes: [mujoco:hopper]}
struct SuiteSpec {
  std::string name;
  std::string origin;  // the file it came from
  std::vector<std::string> scenes;
  std::vector<std::uint64_t> seeds;
  std::vector<SuiteMethod> methods;
  std::string vehicle_file;  // "" = the vehicle defaults
  // Scene (as the suite names it) -> its query files, absolute, in the
  // suite's order (never empty); checked against the scene when the suite is read.
  std::map<std::string, std::vector<std::string>> queries;
};

// One cell: a method on a scene with a seed, in directory `dir` (relative to
// the suite's output directory) `cells/<label>/<scene>/seed-<seed>`.
struct SuiteCell {
  const SuiteMethod* method;
  int method_index;  // order in the suite file, kept by the report
  int scene_index;
  std::string scene;
  std::uint64_t seed;
  std::string dir;
};

// Strict reading, like scene files: InputError with file, field, reason.
SuiteSpec load_suite(const std::string& file);
std::vector<SuiteCell> suite_cells(const SuiteSpec& spec);
// A cell's name, METHOD/SCENE/seed-K: its directory without "cells/". The
// progress lines and `suite --only` call cells by it.
std::string cell_name(const std::string& cell_dir);

// A scene argument as the cells see it: built-in names stay names, file
// paths are made absolute relative to the suite file.
std::string resolve_suite_scene(const SuiteSpec& spec, const std::string& scene);

// The directory name of a scene's cells: the built-in name, the file's
// stem, or for a MuJoCo task its name with '-' for ':' (mujoco-hopper).
std::string suite_scene_key(const std::string& scene);

}  // namespace uavbench
