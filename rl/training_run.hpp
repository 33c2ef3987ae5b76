#pragma once

// The UAV training run of rl::train() (trainer.hpp), one class in three
// sources: the loop (trainer.cpp), its demonstrations and reverse
// curriculum (training_run_demonstrations.cpp), its checkpoints and
// outputs (training_run_records.cpp). Private to rl.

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

#include "uavbench/rl/trainer.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/version.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/agent_registry.hpp"
#include "uavbench/rl/checkpoint.hpp"
#include "uavbench/rl/demonstration.hpp"
#include "uavbench/rl/demonstration_buffer.hpp"
#include "uavbench/rl/exploring_start.hpp"
#include "uavbench/rl/hindsight_relabeller.hpp"
#include "uavbench/rl/math_backend.hpp"
#include "uavbench/rl/observation_normalizer.hpp"
#include "uavbench/rl/policy_rollout.hpp"
#include "uavbench/rl/random.hpp"
#include "uavbench/rl/replay_buffer.hpp"
#include "uavbench/rl/resume_check.hpp"
#include "uavbench/rl/reverse_curriculum.hpp"
#include "uavbench/rl/training_log.hpp"
#include "uavbench/rl/training_state.hpp"
#include "uavbench/rl/uav_task.hpp"

namespace uavbench::rl {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Everything a run needs, built once; train() drives it.
class TrainingRun {
 public:
  explicit TrainingRun(const TrainRequest& request);
  TrainResult run();

 private:
  void start_fresh();
  void resume_from(const std::string& file);
  void apply_settings(const SettingList& settings);
  void build(const std::string& scene_yaml);
  std::optional<UavState> reset_for_episode(int episode);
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
  int fly_and_store_episode();
  bool run_updates(int count);
  void evaluate();
  void save_state();
  void save_checkpoint();
  TrainResult stop_diverged();
  TrainResult stop_interrupted();
  TrainResult finish();
  PolicyInfo policy_info() const;
  double wall_s() const { return history_.wall_before_s + seconds_since(session_start_); }
  void log_start() const;
  void log_progress() const;
  // The tables and run.json, written together (FileBatch): a run's
  // directory never has a path or tables that its run.json does not describe.
  // `status`: to_string(TrainStatus), or "running" while training.
  void write_outputs(const std::string& status, const std::optional<PolicyRollout>& final_rollout = std::nullopt) const;
  std::string run_json(const std::string& status, const std::optional<PolicyRollout>& final_rollout) const;
  std::string file(const CellFile& f) const { return f.in_out(out_dir_).string(); }

  TrainRequest request_;
  std::string out_dir_;

  // What the run is: names, settings, scene.
  std::string agent_name_;
  TrainingIdentity identity_;
  Settings trainer_settings_;
  TrainerConfig config_;
  std::unique_ptr<Agent> agent_;

  // Built from the above.
  std::unique_ptr<UavTask> task_;  // the learner's scene (learner_scene()), as HER relabels it
  std::unique_ptr<UavEnvironment> eval_environment_;
  std::unique_ptr<ReplayBuffer> buffer_;
  std::unique_ptr<HindsightRelabeller> relabeller_;
  Batch batch_;
  ObservationNormalizer normalizer_;
  ActionScaling scaling_;
  TrainingGenerators generators_;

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

  // This session only.
  Clock::time_point session_start_;
  int session_first_episode_ = 0;
  UpdateLosses last_losses_;
  std::string divergence_;
};

}  // namespace uavbench::rl
