#include "uavbench/rl/locomotion_state.hpp"

#include "uavbench/core/io.hpp"
#include "uavbench/rl/random.hpp"

namespace uavbench::rl {

void save_locomotion_state(const std::string& file, const LocomotionIdentity& identity, const PolicyInfo& policy,
                           const Agent& agent, const LocomotionHistory& history, double wall_s,
                           const TrainingGenerators& generators, const ReplayBuffer& buffer) {
  BinaryWriter out;
  out.write_string(identity.scene);
  out.write_u64(identity.seed);
  out.write_u64(identity.target_steps);
  out.write_u64(identity.trainer_settings.size());
  for (const auto& [key, value] : identity.trainer_settings) {
    out.write_string(key);
    out.write_string(value);
  }
  write_policy(out, policy, agent);
  out.write_u64(history.env_steps);
  out.write_u64(static_cast<std::uint64_t>(history.episode));
  out.write_u64(history.updates);
  out.write_f64(wall_s);
  out.write_f64(history.update_s);
  out.write_f64(history.env_s);
  out.write_f64(history.best_mean_return);
  out.write_u64(history.best_env_steps);
  save_generator(out, generators.replay);
  save_generator(out, generators.her);
  save_generator(out, generators.warmup);
  out.write_u64(history.curve.size());
  for (const LocomotionEpisodeRow& row : history.curve) {
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    out.write_u64(static_cast<std::uint64_t>(row.steps));
    out.write_u64(row.env_steps);
    out.write_f64(row.episode_return);
    out.write_u32(row.terminated ? 1u : 0u);
    out.write_f64(row.goal);
    out.write_f64(row.mean_velocity);
    out.write_f64(row.wall_s);
  }
  out.write_u64(history.evals.size());
  for (const LocomotionEvalRow& row : history.evals) {
    out.write_u64(row.env_steps);
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    for (double value : {row.mean_return, row.std_return, row.min_return, row.max_return, row.mean_steps,
                         row.velocity_error}) {
      out.write_f64(value);
    }
  }
  buffer.save(out);
  write_file_atomically(file, encode_checkpoint(CheckpointKind::kLocomotionState, out.bytes()));
}

LocomotionStateReader::LocomotionStateReader(const std::string& file)
    : payload_(decode_checkpoint(read_file(file, kMaxTrainingStateBytes), CheckpointKind::kLocomotionState, file)),
      in_(payload_.reader(file)) {}

LocomotionIdentity LocomotionStateReader::read_identity() {
  LocomotionIdentity identity;
  identity.scene = in_.read_string();
  identity.seed = in_.read_u64();
  identity.target_steps = in_.read_u64();
  const std::uint64_t count = in_.read_u64();
  if (count > 1000) in_.fail("corrupt trainer settings");
  for (std::uint64_t i = 0; i < count; ++i) {
    std::string key = in_.read_string();
    std::string value = in_.read_string();
    identity.trainer_settings.emplace_back(std::move(key), std::move(value));
  }
  return identity;
}

LoadedPolicy LocomotionStateReader::read_policy() { return rl::read_policy(in_); }

void LocomotionStateReader::read_history(LocomotionHistory* history, TrainingGenerators* generators) {
  history->env_steps = in_.read_u64();
  history->episode = static_cast<int>(in_.read_u64());
  history->updates = in_.read_u64();
  history->wall_before_s = in_.read_f64();
  history->update_s = in_.read_f64();
  history->env_s = in_.read_f64();
  history->best_mean_return = in_.read_f64();
  history->best_env_steps = in_.read_u64();
  load_generator(in_, &generators->replay);
  load_generator(in_, &generators->her);
  load_generator(in_, &generators->warmup);
  const std::uint64_t rows = in_.read_u64();
  if (rows != static_cast<std::uint64_t>(history->episode)) in_.fail("corrupt training state (curve length)");
  history->curve.clear();
  for (std::uint64_t i = 0; i < rows; ++i) {
    LocomotionEpisodeRow row;
    row.episode = static_cast<int>(in_.read_u64());
    row.steps = static_cast<int>(in_.read_u64());
    row.env_steps = in_.read_u64();
    row.episode_return = in_.read_f64();
    row.terminated = in_.read_u32() != 0;
    row.goal = in_.read_f64();
    row.mean_velocity = in_.read_f64();
    row.wall_s = in_.read_f64();
    history->curve.push_back(row);
  }
  const std::uint64_t eval_rows = in_.read_u64();
  if (eval_rows > history->env_steps + 1) in_.fail("corrupt training state (evaluations)");
  history->evals.clear();
  for (std::uint64_t i = 0; i < eval_rows; ++i) {
    LocomotionEvalRow row;
    row.env_steps = in_.read_u64();
    row.episode = static_cast<int>(in_.read_u64());
    for (double* value : {&row.mean_return, &row.std_return, &row.min_return, &row.max_return, &row.mean_steps,
                          &row.velocity_error}) {
      *value = in_.read_f64();
    }
    history->evals.push_back(row);
  }
}

void LocomotionStateReader::read_buffer(ReplayBuffer* buffer) { buffer->load(in_); }

void LocomotionStateReader::finish() {
  if (in_.remaining() != 0) in_.fail("corrupt training state (unread bytes)");
}

}  // namespace uavbench::rl
