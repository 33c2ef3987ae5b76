#pragma once

// The one run of the off-policy loop (off_policy_loop.hpp) for every
// environment behind the interface (environment.hpp), one class in four
// sources: how it is made and resumed (trainer.cpp), its episodes, updates
// and evaluations (training_run_episodes.cpp), its checkpoints and
// outputs (training_run_records.cpp), and the parts a run on a UAV scene
// has when its settings ask for them: exploring and demonstration starts,
// the margins' scores, the reverse curriculum and DAgger
// (training_run_flights.cpp, training_run_demonstrations.cpp). What differs
// between environments is data: the registry entry's loop defaults (a
// budget of episodes or of steps, updates after every episode or step),
// its capabilities (a flyable scene), the interface's goals and info.
// Private to rl.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include "off_policy_loop.hpp"
#include "uavbench/rl/training/trainer.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/version.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/training/demonstration.hpp"
#include "uavbench/rl/replay/demonstration_buffer.hpp"
#include "uavbench/rl/training/exploring_start.hpp"
#include "uavbench/rl/training/hindsight_relabeller.hpp"
#include "uavbench/rl/nn/math_backend.hpp"
#include "uavbench/rl/training/observation_normalizer.hpp"
#include "uavbench/rl/training/policy_evaluation.hpp"
#include "uavbench/rl/training/policy_rollout.hpp"
#include "uavbench/rl/nn/random.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/training/resume_check.hpp"
#include "uavbench/rl/training/reverse_curriculum.hpp"
#include "uavbench/rl/training/training_log.hpp"
#include "uavbench/rl/training/training_state.hpp"
#include "uavbench/rl/training/uav_task.hpp"

namespace uavbench::rl {

// Everything a run needs, built once; the loop drives it.
class TrainingRun final : public OffPolicyLoop {
 public:
  explicit TrainingRun(const TrainRequest& request);

 private:
  // OffPolicyLoop: the environment's loop defaults (its registry entry):
  // the paper's loop on the UAV scenes (updates after every episode, a
  // budget and cadence of episodes), SB3's on the MuJoCo tasks (an update
  // after every step, a budget and cadence of steps).
  Schedule schedule() const override {
    return {loop_.train_freq, loop_.budget, config_.eval_every, config_.progress_every,
            static_cast<std::uint64_t>(config_.warmup_steps)};
  }
  Progress progress() const override {
    return {history_.episode, history_.env_steps,
            counted_in_steps() ? history_.env_steps < identity_.target_steps
                               : history_.episode < identity_.target_episodes};
  }
  void begin_episode() override;
  bool step_and_store() override;
  int updates_after_episode() const override { return episode_.updates; }
  void sample_batch() override;
  void record_updates(int count, double seconds, const LossAverager& losses) override;
  void evaluate() override;
  void record_evaluation(const EvalRow& row);
  bool checkpoint_due() const override;
  void save_checkpoint() override;
  // How a run ends, what it writes and says while it runs (training_run_records.cpp).
  TrainResult finish() override;
  TrainResult stop_diverged() override;
  void begin_session() override {
    session_first_episode_ = history_.episode;
    session_first_step_ = history_.env_steps;
  }
  void log_start() const override;
  void log_progress() const override;
  void write_status(const std::string& status) const override { write_outputs(status); }
  std::string running_record() const override { return run_json("running", std::nullopt); }

  void start_fresh() override;
  void resume_from(const std::string& file) override;
  // The environments, buffer, relabeller and generators, from what the run is.
  void build();
  void end_episode(bool terminated);
  bool counted_in_steps() const { return loop_.budget == LoopDefaults::Unit::kStep; }
  // Transitions go to the buffer through the relabeller at the episode's
  // end (HER), or as they happen.
  bool relabels() const { return relabeller_ && relabeller_->strategy() != HerStrategy::kNone; }
  TableColumns table_columns() const;

  // The parts of a run on a flyable (UAV) scene (training_run_flights.cpp).
  std::optional<UavState> reset_for_episode(int episode);
  void start_flight();
  void end_flight(const EpisodeRecord& record, CurveRow& row, bool trained_landing);
  void evaluate_flight();

  // Demonstrations, the reverse curriculum and DAgger (training_run_demonstrations.cpp).
  void replay_demonstrations(bool fresh);
  void pretrain_on_demonstrations();
  Demonstration replay_input(DemonstrationInput& input) const;
  // DAgger (demo_dagger_every): after an episode from the scene's start
  // that did not land clean, every so many, the teacher answers from a
  // state it visited; a clean answer joins the demonstrations' buffer.
  void ask_teacher(const EpisodeRecord& episode, const CurveRow& row);
  int dagger_label_capacity() const;
  void save_demonstrations(BinaryWriter& out) const;
  void load_demonstrations(BinaryReader& in);
  bool has_demonstrations() const { return !demonstration_inputs_.empty(); }
  // The agent's inputs and outputs, as the environment gives them.
  int observation_size() const { return environment_->observation_size(); }
  int action_size() const { return environment_->action_size(); }
  bool has_random_starts() const { return config_.exploring_starts > 0.0 || curriculum_ != nullptr; }
  // Where an episode starts on a demonstration: which one, at which of its
  // states, and the curriculum's own index, which its outcome is recorded at
  // (the same as the state along one demonstration; steps from the end of
  // the longest along a library's).
  struct DemonstrationStart {
    int demonstration = 0;
    int state = 0;
    int curriculum_index = 0;
  };
  std::optional<DemonstrationStart> demonstration_start(int episode) const;
  // A library's entries each answer their own query: the curriculum runs
  // along the one an episode draws.
  bool curriculum_per_query() const { return !curriculum_demonstrations_.empty(); }
  SettingList recorded_trainer_settings() const;
  SettingList recorded_agent_settings() const;
  void save_state();
  PolicyInfo policy_info() const;
  double wall_s() const { return history_.wall_before_s + seconds_since(session_start_); }
  // The tables and run.json, written together (FileBatch): a run's
  // directory never has a path or tables that its run.json does not describe.
  // `status`: to_string(TrainStatus), or "running" while training.
  void write_outputs(const std::string& status, const std::optional<PolicyRollout>& final_rollout = std::nullopt) const;
  std::string run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const;

  // What the run is: names, settings, scene, and how its environment trains.
  TrainingIdentity identity_;
  TrainerConfig config_;
  LoopDefaults loop_;
  EnvironmentCapabilities capabilities_;

  // Built from the above: the environment the agent trains on (as HER
  // relabels it) and the one it is evaluated on.
  std::unique_ptr<Environment> environment_;
  std::unique_ptr<Environment> evaluation_environment_;  // not on a flyable scene, which flies eval_scene_
  // On a flyable scene: environment_ as the UAV task (its learner_scene())
  // and the scene itself, which evaluations, the final path and every score use.
  UavTask* task_ = nullptr;
  std::unique_ptr<UavEnvironment> eval_scene_;
  int velocity_info_ = -1;  // the info index of "forward_velocity", -1 without
  bool draws_goals_ = false;  // the loop draws each episode's goal (GoalEnvironment::draw_training_goal)

  // Demonstrations (docs/learners.md, "Demonstrations"): what was handed in
  // (saved), their replays, their own buffer (saved) and the reverse
  // curriculum along the best one that lands, or, from a library, along
  // the one each episode draws of those that land clean (saved). All empty
  // without.
  std::vector<DemonstrationInput> demonstration_inputs_;
  std::vector<Demonstration> demonstrations_;
  std::unique_ptr<DemonstrationBuffer> demonstration_buffer_;
  std::unique_ptr<ReverseCurriculum> curriculum_;
  int curriculum_demonstration_ = -1;
  std::vector<int> curriculum_demonstrations_;  // from a library: the entries an episode draws from
  StateTeacher teacher_;        // DAgger's, when demo_dagger_every > 0
  int failed_from_start_ = 0;   // episodes from the scene's start that did not land clean (from the curve)

  // Progress, saved with the training state.
  TrainingHistory history_;
  int checkpoint_episode_ = 0;
  std::uint64_t checkpoint_steps_ = 0;
  bool checkpoint_saved_ = false;

  // The episode in flight (never saved: checkpoints fall between episodes).
  struct Episode {
    std::optional<UavState> explore;             // its exploring start, if it has one
    std::optional<DemonstrationStart> demonstration_start;  // where on which demonstration it starts, if it starts on one
    GoalEpisode goals;      // on an environment with goals: every step, for relabelling and the flight's scores
    CurveRow row;
    double velocity_sum = 0.0;
    int warmup_steps = 0;  // of its steps, those with random actions
    int updates = 0;       // the gradient steps it earned, once it has ended
  };
  Episode episode_;
  std::vector<float> observation_, next_observation_, action_;
  std::vector<double> info_, goal_;

  // This session only.
  int session_first_episode_ = 0;
  std::uint64_t session_first_step_ = 0;
};

}  // namespace uavbench::rl
