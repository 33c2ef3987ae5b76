#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/training/observation_normalizer.hpp"
#include "uavbench/core/settings_file.hpp"

namespace uavbench::rl {

// Checkpoint files (policy.bin, best.bin, training_state.bin):
//
//   "UAVBCKPT"  8 bytes magic
//   u32         format version (kCheckpointFormatVersion)
//   u32         kind (policy or training state)
//   u64         payload length
//   payload
//   u64         FNV-1a of the payload
//
// Loading checks each of these and says which one failed: a truncated,
// corrupted, foreign or newer file is a one-line InputError, never garbage
// weights. Files are written atomically (temporary file, then rename), so a
// crash leaves the previous checkpoint intact.
// Version 2: agents also store their normal distributions' cached draw.
// Version 3: the observation normalisation also stores its goal features'
// scale (observation_normalizer.hpp); version 2 files are read as without.
// Version 4: a training state also stores the rows of losses.csv
// (training_state.hpp); older ones are read as having none.
inline constexpr std::uint32_t kCheckpointFormatVersion = 4;
inline constexpr std::uint32_t kOldestReadableCheckpointVersion = 2;
// Largest checkpoint read: a training state holds the whole replay buffer
// (a million transitions is a few hundred MB); a policy is a few MB.
inline constexpr std::size_t kMaxTrainingStateBytes = std::size_t{8} << 30;
inline constexpr std::size_t kMaxPolicyBytes = std::size_t{1} << 30;
// kLocomotionState: the training state of a MuJoCo run (training_state.hpp).
enum class CheckpointKind : std::uint32_t { kPolicy = 1, kTrainingState = 2, kLocomotionState = 3 };

// The kind of the checkpoint in `file`, read from its header only; nullopt
// when the file is missing or is not a checkpoint (decode_checkpoint says why).
std::optional<CheckpointKind> peek_checkpoint_kind(const std::string& file);

std::string encode_checkpoint(CheckpointKind kind, const std::string& payload);
// A checkpoint's payload with the format version it was written in.
struct CheckpointPayload {
  std::string bytes;
  std::uint32_t version = kCheckpointFormatVersion;
  // A reader of `bytes` that knows `version` (BinaryReader::format_version),
  // valid while this payload lives; `file` names the source in errors.
  BinaryReader reader(const std::string& file) const;
};
// `file` names the source in errors.
CheckpointPayload decode_checkpoint(const std::string& bytes, CheckpointKind kind, const std::string& file);

// A policy: which agent with which settings, the spaces, the observation
// normalisation and action scaling it was trained with, and its state.
struct PolicyInfo {
  std::string agent_name;      // registry name, e.g. "sacher"
  SettingList agent_settings;  // every tunable, resolved
  AgentContext context;
  ObservationNormalizer normalizer;
  ActionScaling action_scaling;
  int episode = 0;  // training episodes behind this policy
};

void write_policy(BinaryWriter& out, const PolicyInfo& info, const Agent& agent);
struct LoadedPolicy {
  PolicyInfo info;
  std::unique_ptr<Agent> agent;  // set up and loaded
};
LoadedPolicy read_policy(BinaryReader& in);

void save_policy_file(const std::string& file, const PolicyInfo& info, const Agent& agent);
LoadedPolicy load_policy_file(const std::string& file);

// A policy about to fly a UAV scene must have the scene's spaces; one of
// another task (a MuJoCo one) is an InputError naming `file`.
void check_uav_policy(const LoadedPolicy& policy, const std::string& file);

}  // namespace uavbench::rl
