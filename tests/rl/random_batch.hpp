#pragma once

#include <random>

#include "uavbench/rl/replay/replay_buffer.hpp"

namespace uavbench::rl::testing {

// A minibatch of N(0, 0.25) observations and actions and N(0, 1) rewards,
// the same for the same seed: something for an update to chew on.
inline Batch random_batch(int observation_size, int action_size, int size, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  Batch batch(observation_size, action_size, size);
  for (Matrix* m : {&batch.observations, &batch.next_observations, &batch.actions}) {
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = 0.5f * normal(rng);
  }
  for (int b = 0; b < size; ++b) batch.rewards[b] = normal(rng);
  return batch;
}

}  // namespace uavbench::rl::testing
