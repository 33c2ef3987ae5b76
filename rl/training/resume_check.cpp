#include "uavbench/rl/training/resume_check.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench::rl {

std::string training_state_file(const std::string& out_dir) {
  return kTrainStateFile.in_out(out_dir).string();
}

namespace {

// A run killed before its first checkpoint left run.json saying "running"
// and no training state: nothing of it can be continued, and nothing is
// lost by starting it over.
bool killed_before_first_checkpoint(const std::string& out_dir) {
  const std::filesystem::path run_json = kTrainRunFile.in_out(out_dir);
  if (std::filesystem::exists(training_state_file(out_dir)) || !std::filesystem::exists(run_json)) return false;
  try {
    return nlohmann::json::parse(read_file(run_json.string())).value("status", "") == "running";
  } catch (const std::exception&) {
    return false;  // not a run.json we wrote: leave it to the user
  }
}

}  // namespace

void check_fresh_start(const TrainRequest& request) {
  const std::string& out_dir = request.out_dir;
  if (killed_before_first_checkpoint(out_dir)) return;
  if (std::filesystem::exists(training_state_file(out_dir)) ||
      std::filesystem::exists(kTrainRunFile.in_out(out_dir))) {
    throw InputError(out_dir + " already holds a run; use --resume " + out_dir + " to continue it, or another --out");
  }
}

void check_resumable(const TrainRequest& request) {
  if (!request.demonstrations.empty()) {
    throw InputError("cannot resume with --demonstrations: a resumed run keeps the demonstrations it started with");
  }
  const std::string state_file = training_state_file(request.out_dir);
  if (killed_before_first_checkpoint(request.out_dir)) {
    throw InputError("cannot resume: " + request.out_dir + " holds a run stopped before its first checkpoint; " +
                     "nothing to continue: run the same command without --resume to start it over");
  }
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
