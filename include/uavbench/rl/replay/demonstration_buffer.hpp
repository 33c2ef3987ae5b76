#pragma once

#include <random>

#include "uavbench/rl/replay/replay_buffer.hpp"

namespace uavbench::rl {

// The demonstrations' own replay buffer, apart from the agent's experience:
// sized once for every demonstration transition (with its hindsight copies),
// so the agent's ring never evicts them however long the run (Nair et al.
// 2018, "Overcoming exploration in reinforcement learning with
// demonstrations", Sec. 4). Each minibatch takes a fixed share of its
// columns from here, the rest from the experience.
class DemonstrationBuffer {
 public:
  DemonstrationBuffer(int capacity, int observation_size, int action_size, double fraction);

  ReplayBuffer& transitions() { return transitions_; }
  const ReplayBuffer& transitions() const { return transitions_; }
  double fraction() const { return fraction_; }

  // Columns of a minibatch of `batch_size` drawn from the demonstrations:
  // round(fraction * batch_size), and none while the buffer is empty.
  int columns(int batch_size) const;

  // Fills `batch`: columns [0, k) from the demonstrations, [k, B) from
  // `experience`, and records k in batch->demonstrations.
  void sample(const ReplayBuffer& experience, std::mt19937_64& rng, Batch* batch) const;

 private:
  ReplayBuffer transitions_;
  double fraction_;
};

}  // namespace uavbench::rl
