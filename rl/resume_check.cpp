#include "uavbench/rl/resume_check.hpp"

#include <filesystem>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

std::string training_state_file(const std::string& out_dir) {
  return (std::filesystem::path(out_dir) / "training_state.bin").string();
}

void check_fresh_start(const TrainRequest& request) {
  const std::string& out_dir = request.out_dir;
  if (std::filesystem::exists(training_state_file(out_dir)) ||
      std::filesystem::exists(std::filesystem::path(out_dir) / "run.json")) {
    throw InputError(out_dir + " already holds a run; use --resume " + out_dir + " to continue it, or another --out");
  }
}

void check_resumable(const TrainRequest& request) {
  if (!request.demonstrations.empty()) {
    throw InputError("cannot resume with --demonstrations: a resumed run keeps the demonstrations it started with");
  }
  const std::string state_file = training_state_file(request.out_dir);
  if (!std::filesystem::exists(state_file)) {
    throw InputError("cannot resume: " + state_file + " does not exist (start the run without --resume)");
  }
}

void check_resume_matches(const TrainRequest& request, const SavedRun& saved) {
  const std::string& out_dir = request.out_dir;
  if (!request.agent.empty() && request.agent != saved.agent) {
    throw InputError("cannot resume: " + out_dir + " is a " + saved.agent + " run, not " + request.agent);
  }
  if (!request.scene.empty() && request.scene != saved.scene_source) {
    throw InputError("cannot resume: " + out_dir + " was trained on scene " + saved.scene_source + ", not " +
                     request.scene);
  }
  if (request.seed_given && request.seed != saved.seed) {
    throw InputError("cannot resume: " + out_dir + " has seed " + std::to_string(saved.seed) + ", not " +
                     std::to_string(request.seed));
  }
  if (!request.settings.empty()) {
    throw InputError("cannot resume with --set/--config: a resumed run keeps the settings it started with");
  }
}

void check_resume_target(int target_episodes, int episodes_done) {
  if (target_episodes < episodes_done) {
    throw InputError("cannot resume to " + std::to_string(target_episodes) + " episodes: the run already has " +
                     std::to_string(episodes_done));
  }
}

}  // namespace uavbench::rl
