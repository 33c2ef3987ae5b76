#pragma once

#include <random>

#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

// A minibatch, one transition per column, sized once and refilled by
// ReplayBuffer::sample. Actions are normalised to [-1, 1].
struct Batch {
  Batch() = default;
  Batch(int observation_size, int action_size, int batch_size);
  int size() const { return static_cast<int>(rewards.size()); }

  Matrix observations;       // s_t (with its goal)       obs x B
  Matrix actions;            // a_t                         A x B
  RowVector rewards;         // r(s_{t+1}, g)               1 x B
  Matrix next_observations;  // s_{t+1} (same goal)        obs x B
  RowVector dones;           // 1 when s_{t+1} is terminal  1 x B
  // Columns [0, demonstrations) come from the demonstration buffer: the
  // only ones a behaviour-cloning term may look at. 0 without demonstrations.
  int demonstrations = 0;
};

// The replay buffer D: a ring of fixed capacity (paper, Table II: 1e6) that
// overwrites its oldest transition when full, sampled uniformly with
// replacement from the run's seeded generator. Storage is allocated once.
class ReplayBuffer {
 public:
  ReplayBuffer(int capacity, int observation_size, int action_size);

  void add(const float* observation, const float* action, float reward, const float* next_observation, bool done);

  // Fills every column of `batch` with a uniformly drawn stored transition.
  // Needs at least one transition.
  void sample(std::mt19937_64& rng, Batch* batch) const;
  // The same for columns [first, first + count) only: a minibatch drawn
  // partly from this buffer and partly from another (demonstrations).
  void sample_columns(std::mt19937_64& rng, Batch* batch, int first, int count) const;

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int observation_size() const { return static_cast<int>(observations_.rows()); }
  int action_size() const { return static_cast<int>(actions_.rows()); }

  // Column i of the storage (for tests and the relabeller's checks).
  Eigen::Ref<const Vector> observation(int i) const { return observations_.col(i); }
  Eigen::Ref<const Vector> next_observation(int i) const { return next_observations_.col(i); }
  float action(int i, int j = 0) const { return actions_(j, i); }
  float reward(int i) const { return rewards_[i]; }
  bool done(int i) const { return dones_[i] != 0.0f; }

  // Stored transitions only (not the unused capacity), for resuming a run.
  void save(BinaryWriter& out) const;
  // `into_larger`: a buffer saved with a smaller capacity loads too, as long
  // as it never filled up (the demonstrations' buffer, which DAgger's
  // labels grow, is sized for the run's target, which a resume may raise).
  void load(BinaryReader& in, bool into_larger = false);

 private:
  int capacity_;
  int size_ = 0;
  int next_ = 0;  // where the next transition goes
  Matrix observations_;
  Matrix actions_;
  RowVector rewards_;
  Matrix next_observations_;
  RowVector dones_;
};

}  // namespace uavbench::rl
