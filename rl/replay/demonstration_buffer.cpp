#include "uavbench/rl/replay/demonstration_buffer.hpp"

#include <cmath>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

DemonstrationBuffer::DemonstrationBuffer(int capacity, int observation_size, int action_size, double fraction)
    : transitions_(capacity, observation_size, action_size), fraction_(fraction) {
  if (!(fraction >= 0.0 && fraction <= 1.0)) throw InputError("demo_fraction must be in [0, 1]");
}

int DemonstrationBuffer::columns(int batch_size) const {
  if (transitions_.size() == 0) return 0;
  return static_cast<int>(std::lround(fraction_ * batch_size));
}

void DemonstrationBuffer::sample(const ReplayBuffer& experience, std::mt19937_64& rng, Batch* batch) const {
  const int k = columns(batch->size());
  // Experience first, then the demonstrations, both from the one generator:
  // the order is fixed so that a resumed run draws what an uninterrupted one does.
  if (k < batch->size()) experience.sample_columns(rng, batch, k, batch->size() - k);
  if (k > 0) transitions_.sample_columns(rng, batch, 0, k);
  batch->demonstrations = k;
}

}  // namespace uavbench::rl
