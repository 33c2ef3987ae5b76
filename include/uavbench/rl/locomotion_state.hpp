#pragma once

// training_state.bin of a MuJoCo run (locomotion_trainer.hpp): a checkpoint
// of kind kLocomotionState whose payload is, in this order:
//
//   scene ("mujoco:TASK[-velocity]"), seed, target steps, trainer settings
//   the policy (write_policy)
//   env steps, episode, updates, wall time, update time, MuJoCo time,
//   best mean return and its env steps; replay / HER / warm-up generators
//   curve rows, evaluation rows
//   the replay buffer
//
// Written only between episodes, so that nothing of MuJoCo's state needs
// saving: the next episode's reset is drawn from its own seed.

#include <cstdint>
#include <string>

#include "uavbench/core/settings_file.hpp"
#include "uavbench/rl/checkpoint.hpp"
#include "uavbench/rl/training_log.hpp"
#include "uavbench/rl/replay_buffer.hpp"
#include "uavbench/rl/training_state.hpp"

namespace uavbench::rl {

struct LocomotionIdentity {
  std::string scene;
  std::uint64_t seed = 0;
  std::uint64_t target_steps = 0;
  SettingList trainer_settings;
};

void save_locomotion_state(const std::string& file, const LocomotionIdentity& identity, const PolicyInfo& policy,
                           const Agent& agent, const LocomotionHistory& history, double wall_s,
                           const TrainingGenerators& generators, const ReplayBuffer& buffer);

// Read in the order written: identity and agent first, so that a
// mismatched resume is refused before the buffer is built.
class LocomotionStateReader {
 public:
  explicit LocomotionStateReader(const std::string& file);  // checks magic, kind, version, checksum
  LocomotionIdentity read_identity();
  LoadedPolicy read_policy();
  void read_history(LocomotionHistory* history, TrainingGenerators* generators);
  void read_buffer(ReplayBuffer* buffer);
  void finish();  // refuses bytes left over

 private:
  CheckpointPayload payload_;
  BinaryReader in_;
};

}  // namespace uavbench::rl
