#pragma once

// training_state.bin: everything --resume needs to continue a run bit for
// bit (docs/learners.md, "Outputs of `uavbench train`"): what the run is, the agent
// (networks, Adam moments, temperature), the history, every random
// generator and the replay buffer. A checkpoint of kind kTrainingState
// (checkpoint.hpp) whose payload is, in this order:
//
//   scene source, scene YAML, seed, target episodes, trainer settings
//   the policy (write_policy)
//   episode, env steps, updates, wall time, update time, best return,
//   best episode + 1, replay / HER / warm-up generators
//   curve rows (episode, steps, return, flags, wall_s)
//   evaluation rows (episode, return, flags, steps)
//   since format 4: loss rows (episode, updates, critic, actor, alpha, q, cloned)
//   the replay buffer
//   only in a run with demonstrations: the demonstration section
//   (rl/training/trainer.cpp writes and reads it: the demonstrations' records and
//   paths, their buffer, the reverse curriculum)
//
// A run counted in environment steps (the MuJoCo tasks, and any task whose
// registry entry counts its budget in steps) is a checkpoint of kind
// kLocomotionState whose payload is, in this order:
//
//   scene (e.g. "mujoco:TASK[-velocity]"), seed, target steps, trainer settings
//   the policy (write_policy)
//   env steps, episode, updates, wall time, update time, MuJoCo time,
//   best mean return and its env steps; replay / HER / warm-up generators
//   curve rows, evaluation rows
//   the replay buffer
//
// written only between episodes, so that nothing of MuJoCo's state needs
// saving: the next episode's reset is drawn from its own seed. One writer
// and one reader serve both layouts of the one identity and history; the
// kind of the checkpoint tells them apart.
//
// Files of earlier sessions must keep loading, and a run without
// demonstrations writes what it always did but for what a format version
// adds (checkpoint.hpp).

#include <cstdint>
#include <functional>
#include <random>
#include <string>

#include "uavbench/core/settings_file.hpp"
#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/training/training_log.hpp"

namespace uavbench::rl {

// What the run is, fixed when it starts.
struct TrainingIdentity {
  std::string scene_source;  // as given (built-in name, file, or another kind's scene name)
  std::string scene_yaml;    // a UAV scene resolved, so a resumed run flies the same one; empty for other kinds
  std::uint64_t seed = 0;
  int target_episodes = 0;         // counted in episodes
  std::uint64_t target_steps = 0;  // counted in environment steps
  SettingList trainer_settings;
};

// The checkpoint kind of a run's training state: kTrainingState counted in
// episodes, kLocomotionState counted in steps.
CheckpointKind training_state_kind(bool counted_in_steps);

// The run's own random streams (the agent's are inside the agent).
struct TrainingGenerators {
  std::mt19937_64 replay, her, warmup;
};

// Everything at once, written atomically, in the layout of `kind`
// (training_state_kind()). `wall_s` is the run's wall time so far
// (history.wall_before_s is that of earlier sessions). Only a run counted
// in episodes has a demonstration section.
void save_training_state(const std::string& file, CheckpointKind kind, const TrainingIdentity& identity,
                         const PolicyInfo& policy, const Agent& agent, const TrainingHistory& history, double wall_s,
                         const TrainingGenerators& generators, const ReplayBuffer& buffer,
                         const std::function<void(BinaryWriter&)>& demonstration_section = nullptr);

// Reads a training state in the order it was written: what the run is and
// its agent first (so that a mismatched resume is refused before anything is
// built), then the history and generators, then the buffer.
class TrainingStateReader {
 public:
  // Checks magic, version and checksum; the kind (either layout) is the file's.
  explicit TrainingStateReader(const std::string& file);

  CheckpointKind kind() const { return kind_; }
  bool counted_in_steps() const { return kind_ == CheckpointKind::kLocomotionState; }
  TrainingIdentity read_identity();
  LoadedPolicy read_policy();
  // Curve rows come without random_start (the format predates it).
  void read_history(TrainingHistory* history, TrainingGenerators* generators);
  void read_buffer(ReplayBuffer* buffer);
  // After the buffer: whether a demonstration section follows, and the
  // reader it is read with.
  bool has_demonstration_section() const { return in_.remaining() != 0; }
  BinaryReader& demonstration_section() { return in_; }
  // Refuses bytes left over.
  void finish();

 private:
  void read_episode_history(TrainingHistory* history, TrainingGenerators* generators);
  void read_step_history(TrainingHistory* history, TrainingGenerators* generators);

  CheckpointKind kind_;
  CheckpointPayload payload_;
  BinaryReader in_;
};

}  // namespace uavbench::rl
