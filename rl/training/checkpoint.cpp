#include "uavbench/rl/training/checkpoint.hpp"

#include <cstring>
#include <fstream>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"

namespace uavbench::rl {

namespace {
constexpr char kMagic[8] = {'U', 'A', 'V', 'B', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8;

std::string kind_name(CheckpointKind kind) {
  switch (kind) {
    case CheckpointKind::kPolicy: return "policy";
    case CheckpointKind::kTrainingState: return "training state";
    case CheckpointKind::kLocomotionState: return "MuJoCo training state";
  }
  return "checkpoint";
}
}  // namespace

std::string encode_checkpoint(CheckpointKind kind, const std::string& payload) {
  BinaryWriter out;
  out.bytes().append(kMagic, sizeof kMagic);
  out.write_u32(kCheckpointFormatVersion);
  out.write_u32(static_cast<std::uint32_t>(kind));
  out.write_u64(payload.size());
  out.bytes().append(payload);
  out.write_u64(fnv1a64(payload.data(), payload.size()));
  return std::move(out.bytes());
}

std::optional<CheckpointKind> peek_checkpoint_kind(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char header[kHeaderSize];
  if (!in.read(header, sizeof header) || std::memcmp(header, kMagic, sizeof kMagic) != 0) return std::nullopt;
  BinaryReader fields(header + sizeof kMagic, kHeaderSize - sizeof kMagic, file);
  const std::uint32_t version = fields.read_u32();
  if (version < kOldestReadableCheckpointVersion || version > kCheckpointFormatVersion) return std::nullopt;
  return static_cast<CheckpointKind>(fields.read_u32());
}

BinaryReader CheckpointPayload::reader(const std::string& file) const {
  BinaryReader in(bytes, file);
  in.set_format_version(version);
  return in;
}

CheckpointPayload decode_checkpoint(const std::string& bytes, CheckpointKind kind, const std::string& file) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw InputError(file + ": not a uavbench checkpoint (bad magic bytes)");
  }
  if (bytes.size() < kHeaderSize) throw InputError(file + ": truncated checkpoint header");
  BinaryReader header(bytes.data() + sizeof kMagic, kHeaderSize - sizeof kMagic, file);
  const std::uint32_t version = header.read_u32();
  if (version < kOldestReadableCheckpointVersion || version > kCheckpointFormatVersion) {
    throw InputError(file + ": checkpoint format version " + std::to_string(version) + ", this build reads versions " +
                     std::to_string(kOldestReadableCheckpointVersion) + " to " +
                     std::to_string(kCheckpointFormatVersion));
  }
  const auto stored_kind = static_cast<CheckpointKind>(header.read_u32());
  if (stored_kind != CheckpointKind::kPolicy && stored_kind != CheckpointKind::kTrainingState &&
      stored_kind != CheckpointKind::kLocomotionState) {
    throw InputError(file + ": corrupt checkpoint (unknown kind)");
  }
  if (stored_kind != kind) {
    throw InputError(file + ": holds a " + kind_name(stored_kind) + ", expected a " + kind_name(kind));
  }
  const std::uint64_t length = header.read_u64();
  if (bytes.size() < kHeaderSize + 8 || length != bytes.size() - kHeaderSize - 8) {
    throw InputError(file + ": truncated or padded checkpoint (header says " + std::to_string(length) +
                     " payload bytes, the file has " +
                     std::to_string(bytes.size() >= kHeaderSize + 8 ? bytes.size() - kHeaderSize - 8 : 0) + ")");
  }
  CheckpointPayload payload{bytes.substr(kHeaderSize, length), version};
  BinaryReader trailer(bytes.data() + kHeaderSize + length, 8, file);
  if (trailer.read_u64() != fnv1a64(payload.bytes.data(), payload.bytes.size())) {
    throw InputError(file + ": corrupt checkpoint (checksum mismatch)");
  }
  return payload;
}

void write_policy(BinaryWriter& out, const PolicyInfo& info, const Agent& agent) {
  out.write_string(info.agent_name);
  out.write_u64(info.agent_settings.size());
  for (const auto& [key, value] : info.agent_settings) {
    out.write_string(key);
    out.write_string(value);
  }
  out.write_u64(static_cast<std::uint64_t>(info.context.observation_size));
  out.write_u64(static_cast<std::uint64_t>(info.context.action_size));
  out.write_u64(info.context.seed);
  info.normalizer.save(out);
  out.write_f64(info.action_scaling.scale);
  out.write_f64(info.action_scaling.bias);
  out.write_u64(static_cast<std::uint64_t>(info.episode));
  agent.save_state(out);
}

LoadedPolicy read_policy(BinaryReader& in) {
  LoadedPolicy loaded;
  PolicyInfo& info = loaded.info;
  info.agent_name = in.read_string();
  const AgentRegistry::Entry* entry = nullptr;
  for (const auto& e : AgentRegistry::instance().entries()) {
    if (e.name == info.agent_name) entry = &e;
  }
  if (!entry) in.fail("agent '" + info.agent_name + "' is not known to this build");
  const std::uint64_t settings = in.read_u64();
  if (settings > 10000) in.fail("corrupt settings count");
  for (std::uint64_t i = 0; i < settings; ++i) {
    std::string key = in.read_string();
    std::string value = in.read_string();
    info.agent_settings.emplace_back(std::move(key), std::move(value));
  }
  info.context.observation_size = static_cast<int>(in.read_u64());
  info.context.action_size = static_cast<int>(in.read_u64());
  info.context.seed = in.read_u64();
  // Any task's sizes (a MuJoCo task's too); flying a UAV scene checks for its own (uav_policy_check).
  if (info.context.observation_size < 1 || info.context.observation_size > 4096 || info.context.action_size < 1 ||
      info.context.action_size > 64) {
    in.fail("corrupt spaces: observation size " + std::to_string(info.context.observation_size) + ", action size " +
            std::to_string(info.context.action_size));
  }
  info.normalizer.load(in);
  info.action_scaling.scale = in.read_f64();
  info.action_scaling.bias = in.read_f64();
  info.episode = static_cast<int>(in.read_u64());

  loaded.agent = entry->make();
  for (const auto& [key, value] : info.agent_settings) {
    if (!loaded.agent->settings().has(key)) in.fail("setting '" + key + "' is unknown to agent " + info.agent_name);
    loaded.agent->settings().set(key, value, info.agent_name);
  }
  loaded.agent->setup(info.context);
  loaded.agent->load_state(in);
  return loaded;
}

void save_policy_file(const std::string& file, const PolicyInfo& info, const Agent& agent) {
  BinaryWriter payload;
  write_policy(payload, info, agent);
  write_file_atomically(file, encode_checkpoint(CheckpointKind::kPolicy, payload.bytes()));
}

LoadedPolicy load_policy_file(const std::string& file) {
  const CheckpointPayload payload = decode_checkpoint(read_file(file, kMaxPolicyBytes), CheckpointKind::kPolicy, file);
  BinaryReader in = payload.reader(file);
  LoadedPolicy loaded = read_policy(in);
  if (in.remaining() != 0) in.fail("corrupt checkpoint (" + std::to_string(in.remaining()) + " unread bytes)");
  return loaded;
}

void check_uav_policy(const LoadedPolicy& policy, const std::string& file) {
  const AgentContext& context = policy.info.context;
  const int expected = policy.info.normalizer.size();
  if (context.observation_size != expected || context.action_size != static_cast<int>(kActionSize)) {
    throw InputError(file + ": a policy with observation size " + std::to_string(context.observation_size) +
                     " and action size " + std::to_string(context.action_size) + " cannot fly a UAV scene (" +
                     std::to_string(expected) + " and " + std::to_string(kActionSize) +
                     "): it was trained on another task (a MuJoCo one?)");
  }
}

}  // namespace uavbench::rl
