#pragma once

#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

// Layer normalisation without gain or bias (Ba et al. 2016), per sample
// (column) over a layer's units, between a hidden layer's affine map and its
// activation:
//
//   mu = mean_i z_i,   s = 1 / sqrt(mean_i (z_i - mu)² + eps),   n = (z - mu) s
//
// Backward, from dL/dn (the mean over the column's units written <.>):
//
//   dL/dz = s (dL/dn - <dL/dn> - n <dL/dn ∘ n>)
//
// Ball et al. 2023 ("Efficient online reinforcement learning with offline
// data", RLPD) put it in the critic to keep its values bounded on actions
// and states the data does not cover. Both functions work in place on
// storage sized once and allocate nothing.
inline constexpr float kLayerNormEpsilon = 1e-5f;

// `values` holds z on entry and n on return; `inverse_std` (1 x B) gets s.
void layer_norm_forward(Matrix* values, RowVector* inverse_std);

// `gradient` holds dL/dn on entry and dL/dz on return; `normalized` is n and
// `inverse_std` s of the forward pass.
void layer_norm_backward(const Matrix& normalized, const RowVector& inverse_std, Matrix* gradient);

}  // namespace uavbench::rl
