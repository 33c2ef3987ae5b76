#pragma once

// The off-policy loop of rl::train() (trainer.hpp), once for every
// environment kind, in the manner of Stable-Baselines3's
// OffPolicyAlgorithm.learn() and CleanRL's scripts: start an episode, step
// it with the stochastic policy (random actions during the warm-up) and
// store every step, update, evaluate and checkpoint when due, until the
// budget is spent. What differs between environments is settings
// (Schedule: updates after every step or after every episode, the cadence
// evaluations and progress lines count in), from the environment's
// registry entry. The one run, TrainingRun (training_run.hpp), gives the
// hooks below: how an episode starts and is stored, the tables, the
// training state and run.json. Private to rl.

#include <chrono>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/settings.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/hindsight_relabeller.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/training/trainer.hpp"
#include "uavbench/rl/training/training_log.hpp"
#include "uavbench/rl/training/training_state.hpp"

namespace uavbench::rl {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

class OffPolicyLoop {
 public:
  virtual ~OffPolicyLoop() = default;
  OffPolicyLoop(const OffPolicyLoop&) = delete;
  OffPolicyLoop& operator=(const OffPolicyLoop&) = delete;

  // Trains until the budget is spent, the user stops it (a checkpoint is
  // saved first) or a loss stops being finite.
  TrainResult run();

 protected:
  // InputError without --out.
  explicit OffPolicyLoop(const TrainRequest& request);

  // How the loop runs, from the run's settings.
  struct Schedule {
    // Gradient steps after every environment step past the warm-up (one),
    // or after every episode (as many as its steps past the warm-up).
    LoopDefaults::Unit train_freq = LoopDefaults::Unit::kEpisode;
    // What the budget, evaluations and progress lines count: episodes
    // (checked after every episode) or steps (after every step), an
    // evaluation every `eval_every` and a progress line every `progress_every`.
    LoopDefaults::Unit cadence = LoopDefaults::Unit::kEpisode;
    int eval_every = 1;
    int progress_every = 1;
    std::uint64_t warmup_steps = 0;
  };
  virtual Schedule schedule() const = 0;

  // Episodes and environment steps done over every session, and whether
  // the budget (episodes or steps) has some left.
  struct Progress {
    int episodes = 0;
    std::uint64_t steps = 0;
    bool budget_left = false;
  };
  virtual Progress progress() const = 0;

  // The episode: reset, one step at a time (true when it ended the episode,
  // which is then stored and recorded), and after it the gradient steps it
  // earned (train_freq kEpisode).
  virtual void begin_episode() = 0;
  virtual bool step_and_store() = 0;
  virtual int updates_after_episode() const { return 0; }

  // A minibatch into batch_; a run with a second buffer mixes it in.
  virtual void sample_batch() { buffer_->sample(generators_.replay, &batch_); }
  // After `count` gradient steps (`losses` averages them) that took `seconds`.
  virtual void record_updates(int count, double seconds, const LossAverager& losses) = 0;

  virtual void evaluate() = 0;
  virtual bool checkpoint_due() const = 0;
  virtual void save_checkpoint() = 0;
  // At the start of a session: note where it starts, for the progress lines' rates.
  virtual void begin_session() = 0;
  virtual std::string running_record() const = 0;  // run.json while training
  // The tables and run.json with `status` (to_string(TrainStatus), or "running").
  virtual void write_status(const std::string& status) const = 0;
  virtual void log_start() const = 0;
  virtual void log_progress() const = 0;
  virtual TrainResult stop_diverged() = 0;
  virtual TrainResult finish() = 0;
  // Stopped by the user once a checkpoint is saved: the tables, and how to continue.
  TrainResult stop_interrupted();

  // Resumes the run in --out or starts it afresh, as the request says;
  // what the constructor of a run calls once its settings are declared.
  void start_or_resume();
  virtual void start_fresh() = 0;
  virtual void resume_from(const std::string& state_file) = 0;
  // The trainer's settings, then the agent's, from `settings` (apply_training_settings).
  void apply_settings(const SettingList& settings);
  std::string file(const CellFile& f) const { return f.in_out(out_dir_).string(); }
  // Uniform random actions in [-1, 1], the warm-up's.
  void random_actions(float* action, int count);

  TrainRequest request_;
  std::string out_dir_;
  std::string agent_name_;
  Settings trainer_settings_;
  std::unique_ptr<Agent> agent_;
  std::unique_ptr<ReplayBuffer> buffer_;
  std::unique_ptr<HindsightRelabeller> relabeller_;
  Batch batch_;
  TrainingGenerators generators_;

  // This session only.
  Clock::time_point session_start_;
  UpdateLosses last_losses_;
  std::string divergence_;  // what stopped being finite, for the message and run.json

 private:
  // `count` gradient steps; false when a loss stopped being finite.
  bool train(int count);
  // Evaluations and progress lines due now (after a step or an episode).
  void at_cadence(bool episode_end);
};

}  // namespace uavbench::rl
