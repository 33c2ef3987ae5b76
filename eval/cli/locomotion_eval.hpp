#pragma once

// `uavbench eval --policy DIR` when DIR trained on a MuJoCo task: there is
// no path to replay or fly, so eval runs the training's deterministic
// evaluation (rl/training/policy_evaluation.hpp) on the saved policy, by default
// from the same starts as its evals.csv, and writes it episode by episode.

#include <cstdint>
#include <optional>
#include <string>

namespace uavbench::cli {

struct LocomotionEvalOptions {
  std::string policy;       // train directory (its run.json)
  std::string policy_file;  // its policy.bin or best.bin, known to exist
  std::string scene;               // mujoco:TASK[-velocity]
  std::string out;
  std::optional<int> episodes;          // default: the run's eval_episodes (run.json), else the loop's
  std::optional<std::uint64_t> seed;    // default: the run's seed (run.json)
};

// Writes OUT/summary.json and OUT/episodes.csv, prints the summary on stdout.
int run_locomotion_eval(const LocomotionEvalOptions& options);

}  // namespace uavbench::cli
