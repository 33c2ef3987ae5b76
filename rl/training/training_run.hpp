#pragma once

// The UAV scenes' run of the off-policy loop (off_policy_loop.hpp), one
// class in three sources: its episodes, updates and evaluations
// (trainer.cpp), its demonstrations and reverse curriculum
// (training_run_demonstrations.cpp), its checkpoints and outputs
// (training_run_records.cpp). Private to rl.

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
#include "uavbench/rl/training/policy_rollout.hpp"
#include "uavbench/rl/nn/random.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/training/resume_check.hpp"
#include "uavbench/rl/training/reverse_curriculum.hpp"
#include "uavbench/rl/training/training_log.hpp"
#include "uavbench/rl/training/training_state.hpp"
#include "uavbench/rl/training/uav_task.hpp"

namespace uavbench::rl {

// Everything a run needs, built once; the loop drives it: updates after
// every episode, evaluations, progress lines and checkpoints every so many
// episodes (TrainerConfig), a budget of episodes.
class TrainingRun final : public OffPolicyLoop {
 public:
  explicit TrainingRun(const TrainRequest& request);

 private:
  // OffPolicyLoop: the paper's loop, updates after every episode and a
  // cadence of episodes (TrainerConfig).
  Schedule schedule() const override {
    return {LoopDefaults::Unit::kEpisode, LoopDefaults::Unit::kEpisode, config_.eval_every, config_.progress_every,
            static_cast<std::uint64_t>(config_.warmup_steps)};
  }
  Progress progress() const override {
    return {history_.episode, history_.total_steps, history_.episode < identity_.target_episodes};
  }
  void begin_episode() override;
  bool step_and_store() override;
  int updates_after_episode() const override { return episode_.updates; }
  void sample_batch() override;
  void record_updates(int count, double seconds, const LossAverager& losses) override;
  void evaluate() override;
  bool checkpoint_due() const override { return history_.episode % config_.checkpoint_every == 0; }
  void save_checkpoint() override;
  // How a run ends (trainer.cpp).
  TrainResult finish() override;
  TrainResult stop_diverged() override;
  // What it writes and says while it runs (training_run_records.cpp).
  void begin_session() override { session_first_episode_ = history_.episode; }
  void log_start() const override;
  void log_progress() const override;
  void write_status(const std::string& status) const override { write_outputs(status); }
  std::string running_record() const override { return run_json("running", std::nullopt); }

  void start_fresh() override;
  void resume_from(const std::string& file) override;
  void build(const std::string& scene_yaml);
  std::optional<UavState> reset_for_episode(int episode);
  void end_episode();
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
  // The agent's inputs: the paper's seven, or nine with goal features.
  int observation_size() const { return ObservationNormalizer::size_for(config_.goal_features); }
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

  // What the run is: names, settings, scene.
  TrainingIdentity identity_;
  TrainerConfig config_;

  // Built from the above.
  std::unique_ptr<UavTask> task_;  // the learner's scene (learner_scene()), as HER relabels it
  std::unique_ptr<UavEnvironment> eval_environment_;
  ObservationNormalizer normalizer_;
  ActionScaling scaling_;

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
  bool checkpoint_saved_ = false;

  // The episode in flight (never saved: checkpoints fall between episodes).
  struct Episode {
    std::optional<UavState> explore;             // its exploring start, if it has one
    std::optional<DemonstrationStart> demonstration_start;  // where on which demonstration it starts, if it starts on one
    EpisodeRecord record;
    CurveRow row;
    int warmup_steps = 0;  // of its steps, those with random actions
    int updates = 0;       // the gradient steps it earned, once it has ended
  };
  Episode episode_;

  // This session only.
  int session_first_episode_ = 0;
};

}  // namespace uavbench::rl
