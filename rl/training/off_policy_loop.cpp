#include "off_policy_loop.hpp"

#include <sstream>

#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/rl/nn/math_backend.hpp"
#include "uavbench/rl/training/resume_check.hpp"

namespace uavbench::rl {

OffPolicyLoop::OffPolicyLoop(const TrainRequest& request) : request_(request), out_dir_(request.out_dir) {
  if (out_dir_.empty()) throw InputError("--out DIR is required");
}

void OffPolicyLoop::start_or_resume() {
  if (request_.resume) {
    check_resumable(request_);
    resume_from(training_state_file(out_dir_));
  } else {
    check_fresh_start(request_);
    start_fresh();
  }
}

void OffPolicyLoop::apply_settings(const SettingList& settings) {
  apply_training_settings(trainer_settings_, agent_->settings(), agent_name_, settings);
}

void OffPolicyLoop::random_actions(float* action, int count) {
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (int i = 0; i < count; ++i) action[i] = uniform(generators_.warmup);
}

// The gradient steps (Algorithm 1, lines 19-24).
bool OffPolicyLoop::train(int count) {
  const auto start = Clock::now();
  LossAverager losses;
  bool finite = true;
  int done = 0;
  for (; done < count && finite; ++done) {
    sample_batch();
    last_losses_ = agent_->update(batch_);
    losses.add(last_losses_);
    finite = last_losses_.finite();
  }
  record_updates(done, seconds_since(start), losses);
  if (!finite) {
    std::ostringstream what;
    what << "critic loss " << last_losses_.critic << ", actor loss " << last_losses_.actor << ", temperature loss "
         << last_losses_.temperature;
    divergence_ = what.str();
  }
  return finite;
}

void OffPolicyLoop::at_cadence(bool episode_end) {
  const Schedule s = schedule();
  const Progress done = progress();
  const std::uint64_t count =
      s.cadence == LoopDefaults::Unit::kEpisode ? static_cast<std::uint64_t>(done.episodes) : done.steps;
  if (count % static_cast<std::uint64_t>(s.eval_every) == 0) {
    evaluate();
    write_status("running");
  }
  if (request_.quiet) return;
  // Counted in steps, the lines start with the first episode's end; counted
  // in episodes, the last one has a line too.
  const bool due = count % static_cast<std::uint64_t>(s.progress_every) == 0;
  if (episode_end ? due || !done.budget_left : due && done.episodes > 0) log_progress();
}

TrainResult OffPolicyLoop::stop_interrupted() {
  write_status(to_string(TrainStatus::kInterrupted));
  const Progress done = progress();
  const bool in_steps = schedule().cadence == LoopDefaults::Unit::kStep;
  TrainResult result;
  result.status = TrainStatus::kInterrupted;
  result.episodes_done = done.episodes;
  if (in_steps) result.steps_done = done.steps;
  result.message = "stopped at " + (in_steps ? "step " + std::to_string(done.steps) : "episode " + std::to_string(done.episodes)) +
                   " after saving a checkpoint; continue with: uavbench train --resume " + out_dir_;
  return result;
}

TrainResult OffPolicyLoop::run() {
  create_output_directory(out_dir_, "--out");
  // Two trainers in one directory would overwrite each other's checkpoints.
  const DirectoryLock lock(out_dir_, ".train.lock", out_dir_, "training run");
  set_math_threads(request_.threads);
  session_start_ = Clock::now();
  begin_session();
  if (!request_.quiet) log_start();
  write_file_atomically(file(kTrainRunFile), running_record());  // marks the directory as a run from the start
  const Schedule s = schedule();
  const bool every_step = s.train_freq == LoopDefaults::Unit::kStep;
  const bool step_cadence = s.cadence == LoopDefaults::Unit::kStep;
  while (progress().budget_left) {
    // Collect an episode, storing every step (with HER: its relabelled
    // copies once it has ended, lines 5-18), updating and evaluating as due.
    // A budget reached mid-episode finishes the episode, so that every
    // checkpoint falls between episodes.
    begin_episode();
    for (bool ended = false; !ended;) {
      ended = step_and_store();
      if (every_step && progress().steps > s.warmup_steps && !train(1)) return stop_diverged();
      if (step_cadence) at_cadence(/*episode_end=*/false);
    }
    if (!every_step && !train(updates_after_episode())) return stop_diverged();
    if (!step_cadence) at_cadence(/*episode_end=*/true);
    const bool stop = training_stop_requested();
    if (stop || checkpoint_due()) save_checkpoint();
    if (stop && progress().budget_left) return stop_interrupted();
  }
  return finish();
}

}  // namespace uavbench::rl
