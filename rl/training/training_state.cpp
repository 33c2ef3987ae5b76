#include "uavbench/rl/training/training_state.hpp"

#include "uavbench/core/io.hpp"
#include "uavbench/rl/nn/random.hpp"

#include <optional>

namespace uavbench::rl {

namespace {

// Bits of a curve row's flags.
constexpr std::uint32_t kCurveSuccess = 1u, kCurveCollided = 2u;
// Bits of an evaluation row's flags. Older states wrote 0 or 1 (success
// only), so "collided" is only read when marked known.
constexpr std::uint32_t kEvalLanded = 1u, kEvalCollided = 2u, kEvalCollisionKnown = 4u;

// The parts both kinds' states have, in the same form.
void write_settings(BinaryWriter& out, const SettingList& settings) {
  out.write_u64(settings.size());
  for (const auto& [key, value] : settings) {
    out.write_string(key);
    out.write_string(value);
  }
}

SettingList read_settings(BinaryReader& in) {
  SettingList settings;
  const std::uint64_t count = in.read_u64();
  if (count > 1000) in.fail("corrupt trainer settings");
  for (std::uint64_t i = 0; i < count; ++i) {
    std::string key = in.read_string();
    std::string value = in.read_string();
    settings.emplace_back(std::move(key), std::move(value));
  }
  return settings;
}

void save_generators(BinaryWriter& out, const TrainingGenerators& generators) {
  save_generator(out, generators.replay);
  save_generator(out, generators.her);
  save_generator(out, generators.warmup);
}

void load_generators(BinaryReader& in, TrainingGenerators* generators) {
  load_generator(in, &generators->replay);
  load_generator(in, &generators->her);
  load_generator(in, &generators->warmup);
}

// The generators, then a row per episode done: its episode and steps, then
// what `write_rest` writes of it (the layout's own columns).
template <typename WriteRest>
void write_generators_and_curve(BinaryWriter& out, const TrainingHistory& history,
                                const TrainingGenerators& generators, WriteRest write_rest) {
  save_generators(out, generators);
  out.write_u64(history.curve.size());
  for (const CurveRow& row : history.curve) {
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    out.write_u64(static_cast<std::uint64_t>(row.steps));
    write_rest(row);
  }
}

template <typename ReadRest>
void read_generators_and_curve(BinaryReader& in, TrainingHistory* history, TrainingGenerators* generators,
                               ReadRest read_rest) {
  load_generators(in, generators);
  const std::uint64_t rows = in.read_u64();
  if (rows != static_cast<std::uint64_t>(history->episode)) in.fail("corrupt training state (curve length)");
  history->curve.clear();
  for (std::uint64_t i = 0; i < rows; ++i) {
    CurveRow row;
    row.episode = static_cast<int>(in.read_u64());
    row.steps = static_cast<int>(in.read_u64());
    read_rest(row);
    history->curve.push_back(row);
  }
}

// Counted in episodes (kTrainingState).
void write_episode_layout(BinaryWriter& out, const TrainingIdentity& identity, const PolicyInfo& policy,
                          const Agent& agent, const TrainingHistory& history, double wall_s,
                          const TrainingGenerators& generators) {
  out.write_string(identity.scene_source);
  out.write_string(identity.scene_yaml);
  out.write_u64(identity.seed);
  out.write_u64(static_cast<std::uint64_t>(identity.target_episodes));
  write_settings(out, identity.trainer_settings);
  write_policy(out, policy, agent);
  out.write_u64(static_cast<std::uint64_t>(history.episode));
  out.write_u64(history.env_steps);
  out.write_u64(history.updates);
  out.write_f64(wall_s);
  out.write_f64(history.update_s);
  out.write_f64(history.best_return);
  out.write_u64(static_cast<std::uint64_t>(history.best_episode + 1));
  write_generators_and_curve(out, history, generators, [&out](const CurveRow& row) {
    out.write_f64(row.episode_return);
    out.write_u32((row.success ? kCurveSuccess : 0u) | (row.collided ? kCurveCollided : 0u));
    out.write_f64(row.wall_s);
  });
  out.write_u64(history.evals.size());
  for (const EvalRow& row : history.evals) {
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    out.write_f64(row.episode_return);
    out.write_u32((row.success ? kEvalLanded : 0u) |
                  (row.collided ? kEvalCollisionKnown | (*row.collided ? kEvalCollided : 0u) : 0u));
    out.write_u64(static_cast<std::uint64_t>(row.steps));
  }
  out.write_u64(history.losses.size());
  for (const LossRow& row : history.losses) {
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    out.write_u64(static_cast<std::uint64_t>(row.updates));
    for (double value : {row.critic, row.actor, row.alpha, row.q, row.cloned}) out.write_f64(value);
  }
}

// Counted in steps (kLocomotionState).
void write_step_layout(BinaryWriter& out, const TrainingIdentity& identity, const PolicyInfo& policy,
                       const Agent& agent, const TrainingHistory& history, double wall_s,
                       const TrainingGenerators& generators) {
  out.write_string(identity.scene_source);
  out.write_u64(identity.seed);
  out.write_u64(identity.target_steps);
  write_settings(out, identity.trainer_settings);
  write_policy(out, policy, agent);
  out.write_u64(history.env_steps);
  out.write_u64(static_cast<std::uint64_t>(history.episode));
  out.write_u64(history.updates);
  out.write_f64(wall_s);
  out.write_f64(history.update_s);
  out.write_f64(history.env_s);
  out.write_f64(history.best_return);
  out.write_u64(history.best_env_steps);
  write_generators_and_curve(out, history, generators, [&out](const CurveRow& row) {
    out.write_u64(row.env_steps);
    out.write_f64(row.episode_return);
    out.write_u32(row.terminated ? 1u : 0u);
    out.write_f64(row.goal);
    out.write_f64(row.mean_velocity);
    out.write_f64(row.wall_s);
  });
  out.write_u64(history.evals.size());
  for (const EvalRow& row : history.evals) {
    out.write_u64(row.env_steps);
    out.write_u64(static_cast<std::uint64_t>(row.episode));
    for (double value : {row.episode_return, row.std_return, row.min_return, row.max_return, row.mean_steps,
                         row.velocity_error}) {
      out.write_f64(value);
    }
  }
}

}  // namespace

CheckpointKind training_state_kind(bool counted_in_steps) {
  return counted_in_steps ? CheckpointKind::kLocomotionState : CheckpointKind::kTrainingState;
}

void save_training_state(const std::string& file, CheckpointKind kind, const TrainingIdentity& identity,
                         const PolicyInfo& policy, const Agent& agent, const TrainingHistory& history, double wall_s,
                         const TrainingGenerators& generators, const ReplayBuffer& buffer,
                         const std::function<void(BinaryWriter&)>& demonstration_section) {
  BinaryWriter out;
  if (kind == CheckpointKind::kLocomotionState) {
    write_step_layout(out, identity, policy, agent, history, wall_s, generators);
  } else {
    write_episode_layout(out, identity, policy, agent, history, wall_s, generators);
  }
  buffer.save(out);
  if (demonstration_section) demonstration_section(out);
  write_file_atomically(file, encode_checkpoint(kind, out.bytes()));
}

namespace {

// The kind in the file's header; a file that is none of the two is refused by decode_checkpoint.
CheckpointKind state_kind(const std::string& file) {
  const std::optional<CheckpointKind> kind = peek_checkpoint_kind(file);
  return kind == CheckpointKind::kLocomotionState ? *kind : CheckpointKind::kTrainingState;
}

}  // namespace

TrainingStateReader::TrainingStateReader(const std::string& file)
    : kind_(state_kind(file)),
      payload_(decode_checkpoint(read_file(file, kMaxTrainingStateBytes), kind_, file)),
      in_(payload_.reader(file)) {}

TrainingIdentity TrainingStateReader::read_identity() {
  TrainingIdentity identity;
  identity.scene_source = in_.read_string();
  if (counted_in_steps()) {
    identity.seed = in_.read_u64();
    identity.target_steps = in_.read_u64();
  } else {
    identity.scene_yaml = in_.read_string();
    identity.seed = in_.read_u64();
    identity.target_episodes = static_cast<int>(in_.read_u64());
  }
  identity.trainer_settings = read_settings(in_);
  return identity;
}

LoadedPolicy TrainingStateReader::read_policy() { return rl::read_policy(in_); }

void TrainingStateReader::read_history(TrainingHistory* history, TrainingGenerators* generators) {
  if (counted_in_steps()) {
    read_step_history(history, generators);
  } else {
    read_episode_history(history, generators);
  }
}

void TrainingStateReader::read_episode_history(TrainingHistory* history, TrainingGenerators* generators) {
  history->episode = static_cast<int>(in_.read_u64());
  history->env_steps = in_.read_u64();
  history->updates = in_.read_u64();
  history->wall_before_s = in_.read_f64();
  history->update_s = in_.read_f64();
  history->best_return = in_.read_f64();
  history->best_episode = static_cast<int>(in_.read_u64()) - 1;
  read_generators_and_curve(in_, history, generators, [this](CurveRow& row) {
    row.episode_return = in_.read_f64();
    const std::uint32_t flags = in_.read_u32();
    row.success = flags & kCurveSuccess;
    row.collided = flags & kCurveCollided;
    row.wall_s = in_.read_f64();
  });
  const std::uint64_t rows = history->curve.size();
  const std::uint64_t eval_rows = in_.read_u64();
  if (eval_rows > rows + 1) in_.fail("corrupt training state (evaluations)");
  history->evals.clear();
  for (std::uint64_t i = 0; i < eval_rows; ++i) {
    EvalRow row;
    row.episode = static_cast<int>(in_.read_u64());
    row.episode_return = in_.read_f64();
    const std::uint32_t flags = in_.read_u32();
    row.success = flags & kEvalLanded;
    if (flags & kEvalCollisionKnown) row.collided = (flags & kEvalCollided) != 0;
    row.steps = static_cast<int>(in_.read_u64());
    history->evals.push_back(row);
  }
  history->losses.clear();
  if (in_.format_version() < 4) return;  // kept none
  const std::uint64_t loss_rows = in_.read_u64();
  if (loss_rows > rows) in_.fail("corrupt training state (losses)");
  for (std::uint64_t i = 0; i < loss_rows; ++i) {
    LossRow row;
    row.episode = static_cast<int>(in_.read_u64());
    row.updates = static_cast<int>(in_.read_u64());
    for (double* value : {&row.critic, &row.actor, &row.alpha, &row.q, &row.cloned}) *value = in_.read_f64();
    history->losses.push_back(row);
  }
}

void TrainingStateReader::read_step_history(TrainingHistory* history, TrainingGenerators* generators) {
  history->env_steps = in_.read_u64();
  history->episode = static_cast<int>(in_.read_u64());
  history->updates = in_.read_u64();
  history->wall_before_s = in_.read_f64();
  history->update_s = in_.read_f64();
  history->env_s = in_.read_f64();
  history->best_return = in_.read_f64();
  history->best_env_steps = in_.read_u64();
  read_generators_and_curve(in_, history, generators, [this](CurveRow& row) {
    row.env_steps = in_.read_u64();
    row.episode_return = in_.read_f64();
    row.terminated = in_.read_u32() != 0;
    row.goal = in_.read_f64();
    row.mean_velocity = in_.read_f64();
    row.wall_s = in_.read_f64();
  });
  const std::uint64_t eval_rows = in_.read_u64();
  if (eval_rows > history->env_steps + 1) in_.fail("corrupt training state (evaluations)");
  history->evals.clear();
  for (std::uint64_t i = 0; i < eval_rows; ++i) {
    EvalRow row;
    row.env_steps = in_.read_u64();
    row.episode = static_cast<int>(in_.read_u64());
    for (double* value : {&row.episode_return, &row.std_return, &row.min_return, &row.max_return, &row.mean_steps,
                          &row.velocity_error}) {
      *value = in_.read_f64();
    }
    history->evals.push_back(row);
  }
  history->losses.clear();
}

void TrainingStateReader::read_buffer(ReplayBuffer* buffer) {
  buffer->load(in_);
}

void TrainingStateReader::finish() {
  if (in_.remaining() != 0) in_.fail("corrupt training state (unread bytes)");
}

}  // namespace uavbench::rl
