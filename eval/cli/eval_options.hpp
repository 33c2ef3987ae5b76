#pragma once

// What `uavbench eval` is asked (eval_command.cpp reads the flags) and what
// its two UAV modes share: tracking one path (eval_command.cpp) and
// answering a query file (eval_queries.cpp, docs/generalisation.md).

#include <cstdint>
#include <string>

#include "uavbench/eval/tracking/vehicle_file.hpp"

namespace uavbench::cli {

struct EvalOptions {
  std::string policy;      // train directory with policy.bin / best.bin
  std::string checkpoint = "policy";  // which checkpoint of --policy: policy (final) or best
  std::string path;        // path CSV (t,x,y,z,psi,psi_dot,tau; extra columns ignored)
  std::string queries;     // query file: score the policy on each of its queries
  std::string fallback;    // with --queries: the planner that answers where the flight is not clean
  std::string scene;       // built-in name or YAML file
  std::string out;         // output directory
  std::string vehicle;     // vehicle YAML; empty: parameter set A (docs/hexarotor.md)
  std::string mode;        // overrides the vehicle file's controller mode
  bool start_from_hover = false;
  bool figure = false;     // also draw OUT/tracking_fig7.{png,svg}
  int episodes = 10;       // sampled starts/goals of a randomised scene (--policy)
  std::uint64_t seed = 0;  // first sampled episode's seed
  bool episodes_given = false;  // a MuJoCo task's defaults are its run's (run.json)
  bool seed_given = false;
};


// OPTIONS.policy/CHECKPOINT.bin; InputError when it is not there.
std::string policy_file(const EvalOptions& options);

// The scene the policy was trained on, as its run.json records it.
std::string training_scene(const EvalOptions& options);

// The scene to fly: --scene, else (with --policy) the one the policy was
// trained on.
std::string scene_to_fly(const EvalOptions& options);

// The vehicle file (default parameter set A) with --mode and --start-from-hover applied.
eval::VehicleConfig vehicle_config(const EvalOptions& options);

// `eval --policy DIR --queries FILE [--fallback TEACHER]`.
int run_eval_queries(const EvalOptions& options);

}  // namespace uavbench::cli
