#pragma once

// Whether a `uavbench train` request may start or continue the run in its
// --out directory: each check throws the one-line InputError the user sees.

#include <string>

#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {

// The run's training state file in `out_dir`.
std::string training_state_file(const std::string& out_dir);

// A fresh run needs a directory that holds no run yet, and episodes.
void check_fresh_start(const TrainRequest& request);
// --resume needs a saved state.
void check_resumable(const TrainRequest& request);

// What a resumed run is, as its training state says.
struct SavedRun {
  std::string agent;
  std::string scene_source;
  std::uint64_t seed = 0;
};
// The request's agent, scene and seed, when given, must be the saved run's;
// a resumed run keeps the settings it started with.
void check_resume_matches(const TrainRequest& request, const SavedRun& saved);
// A resumed run continues; it cannot end before the episodes it has.
void check_resume_target(int target_episodes, int episodes_done);

}  // namespace uavbench::rl
