#include "uavbench/rl/replay/replay_buffer.hpp"

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

Batch::Batch(int observation_size, int action_size, int batch_size)
    : observations(Matrix::Zero(observation_size, batch_size)),
      actions(Matrix::Zero(action_size, batch_size)),
      rewards(RowVector::Zero(batch_size)),
      next_observations(Matrix::Zero(observation_size, batch_size)),
      dones(RowVector::Zero(batch_size)) {}

ReplayBuffer::ReplayBuffer(int capacity, int observation_size, int action_size)
    : capacity_(capacity),
      // Uninitialised on purpose: a 1e6 ring is ~70 MB that only the
      // stored columns ever touch.
      observations_(observation_size, capacity),
      actions_(action_size, capacity),
      rewards_(capacity),
      next_observations_(observation_size, capacity),
      dones_(capacity) {
  if (capacity <= 0) throw InputError("replay buffer capacity must be positive");
}

void ReplayBuffer::add(const float* observation, const float* action, float reward, const float* next_observation,
                       bool done) {
  const int n = observation_size();
  observations_.col(next_) = Eigen::Map<const Vector>(observation, n);
  actions_.col(next_) = Eigen::Map<const Vector>(action, action_size());
  rewards_[next_] = reward;
  next_observations_.col(next_) = Eigen::Map<const Vector>(next_observation, n);
  dones_[next_] = done ? 1.0f : 0.0f;
  next_ = (next_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

void ReplayBuffer::sample(std::mt19937_64& rng, Batch* batch) const { sample_columns(rng, batch, 0, batch->size()); }

void ReplayBuffer::sample_columns(std::mt19937_64& rng, Batch* batch, int first, int count) const {
  std::uniform_int_distribution<int> index(0, size_ - 1);
  for (int b = first; b < first + count; ++b) {
    const int i = index(rng);
    batch->observations.col(b) = observations_.col(i);
    batch->actions.col(b) = actions_.col(i);
    batch->rewards[b] = rewards_[i];
    batch->next_observations.col(b) = next_observations_.col(i);
    batch->dones[b] = dones_[i];
  }
}

void ReplayBuffer::save(BinaryWriter& out) const {
  out.write_u64(static_cast<std::uint64_t>(capacity_));
  out.write_u64(static_cast<std::uint64_t>(observation_size()));
  out.write_u64(static_cast<std::uint64_t>(action_size()));
  out.write_u64(static_cast<std::uint64_t>(size_));
  out.write_u64(static_cast<std::uint64_t>(next_));
  const auto columns = static_cast<std::size_t>(size_);
  out.write_floats(observations_.data(), columns * observation_size());
  out.write_floats(actions_.data(), columns * action_size());
  out.write_floats(rewards_.data(), columns);
  out.write_floats(next_observations_.data(), columns * observation_size());
  out.write_floats(dones_.data(), columns);
}

void ReplayBuffer::load(BinaryReader& in, bool into_larger) {
  const auto capacity = in.read_u64();
  const auto observation_size_stored = in.read_u64();
  const auto action_size_stored = in.read_u64();
  const bool fits = into_larger && capacity <= static_cast<std::uint64_t>(capacity_);
  if ((capacity != static_cast<std::uint64_t>(capacity_) && !fits) ||
      observation_size_stored != static_cast<std::uint64_t>(observation_size()) ||
      action_size_stored != static_cast<std::uint64_t>(action_size())) {
    in.fail("mismatched replay buffer (capacity " + std::to_string(capacity) + ", observation size " +
            std::to_string(observation_size_stored) + "); this run uses capacity " + std::to_string(capacity_) +
            ", observation size " + std::to_string(observation_size()));
  }
  const auto size = in.read_u64();
  const auto next = in.read_u64();
  if (size > capacity || next >= capacity) in.fail("corrupt replay buffer header");
  // A ring that has wrapped around would wrap elsewhere in another capacity.
  if (capacity != static_cast<std::uint64_t>(capacity_) && (size == capacity || next != size)) {
    in.fail("a full replay buffer of capacity " + std::to_string(capacity) + " cannot be loaded into capacity " +
            std::to_string(capacity_));
  }
  size_ = static_cast<int>(size);
  next_ = static_cast<int>(next);
  const auto columns = static_cast<std::size_t>(size_);
  in.read_floats(observations_.data(), columns * observation_size(), "replay observations");
  in.read_floats(actions_.data(), columns * action_size(), "replay actions");
  in.read_floats(rewards_.data(), columns, "replay rewards");
  in.read_floats(next_observations_.data(), columns * observation_size(), "replay next observations");
  in.read_floats(dones_.data(), columns, "replay dones");
}

}  // namespace uavbench::rl
