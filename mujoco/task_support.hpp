#pragma once

// The pieces Gymnasium's -v4 locomotion tasks share: the control cost's
// sum of squares, the two kinds of reset noise, and the observation of
// positions followed by velocities (docs/mujoco.md, "The four tasks").

#include <mujoco/mujoco.h>

#include <algorithm>
#include <random>

#include "uavbench/mujoco/portable_random.hpp"

namespace uavbench::mujoco::detail {

// Gymnasium's np.sum(np.square(action)).
inline double sum_of_squares(const double* values, int count) {
  double sum = 0.0;
  for (int i = 0; i < count; ++i) sum += values[i] * values[i];
  return sum;
}

// Gymnasium's min < value < max, false for NaN as numpy's comparisons are.
inline bool strictly_between(double value, double low, double high) { return low < value && value < high; }

// values += U[-scale, scale), one draw per value in order.
inline void add_uniform_noise(double* values, int count, double scale, std::mt19937_64& random) {
  for (int i = 0; i < count; ++i) values[i] += uniform_draw(random, -scale, scale);
}

// values += scale * N(0, 1), one normal per value in order.
inline void add_normal_noise(double* values, int count, double scale, std::mt19937_64& random) {
  for (int i = 0; i < count; ++i) values[i] += scale * standard_normal_draw(random);
}

// qpos from index `first_position` on (the ones before are the position on
// the ground, left out of Gymnasium's observations), then every qvel,
// clipped to [-velocity_limit, velocity_limit].
inline void observe_state(const mjModel& model, const mjData& data, int first_position, double velocity_limit,
                          double* observation) {
  double* out = std::copy(data.qpos + first_position, data.qpos + model.nq, observation);
  for (int i = 0; i < model.nv; ++i) out[i] = std::clamp(data.qvel[i], -velocity_limit, velocity_limit);
}

}  // namespace uavbench::mujoco::detail
