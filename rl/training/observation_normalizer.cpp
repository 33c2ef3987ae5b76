#include "uavbench/rl/training/observation_normalizer.hpp"

#include <algorithm>
#include <cmath>

namespace uavbench::rl {

namespace {
float half_width(const Range& range) { return std::max(0.5f * static_cast<float>(range.hi - range.lo), 1e-3f); }
}  // namespace

ObservationNormalizer ObservationNormalizer::for_scene(const Scene& scene, double goal_feature_scale) {
  const Bounds& b = scene.bounds;
  ObservationNormalizer n;
  const float pi = static_cast<float>(M_PI);
  // x, y, z and the goal's x, y by the scene's bounds; the heading around the
  // start heading by pi; the yaw rate as is (|tau| <= 0.5 keeps it small).
  n.offset = {static_cast<float>(b.x.mid()), static_cast<float>(b.y.mid()), static_cast<float>(b.z.mid()),
              static_cast<float>(scene.start.psi.mid()), 0.0f, static_cast<float>(b.x.mid()),
              static_cast<float>(b.y.mid())};
  n.scale = {half_width(b.x), half_width(b.y), half_width(b.z), pi, 1.0f, half_width(b.x), half_width(b.y)};
  n.goal_feature_scale = static_cast<float>(goal_feature_scale);
  return n;
}

ObservationNormalizer ObservationNormalizer::identity() {
  ObservationNormalizer n;
  n.offset.fill(0.0f);
  n.scale.fill(1.0f);
  return n;
}

void ObservationNormalizer::apply(const Observation& observation, float* out) const {
  for (std::size_t i = 0; i < kObservationSize; ++i) {
    out[i] = (static_cast<float>(observation[i]) - offset[i]) / scale[i];
  }
  if (goal_feature_scale > 0.0f) {
    // Observation = [x, y, z, psi, psi_dot, gx, gy] (uav_state.hpp).
    out[kObservationSize] = std::tanh(static_cast<float>(observation[0] - observation[5]) / goal_feature_scale);
    out[kObservationSize + 1] = std::tanh(static_cast<float>(observation[1] - observation[6]) / goal_feature_scale);
  }
}

void ObservationNormalizer::save(BinaryWriter& out) const {
  out.write_floats(offset.data(), offset.size());
  out.write_floats(scale.data(), scale.size());
  out.write_floats(&goal_feature_scale, 1);
}

void ObservationNormalizer::load(BinaryReader& in) {
  in.read_floats(offset.data(), offset.size(), "observation normalisation offset");
  in.read_floats(scale.data(), scale.size(), "observation normalisation scale");
  for (float s : scale) {
    if (!(s > 0.0f) || !std::isfinite(s)) in.fail("corrupt observation normalisation (scale " + std::to_string(s) + ")");
  }
  goal_feature_scale = 0.0f;  // checkpoint format 2 had no goal features
  if (in.format_version() >= 3) {
    in.read_floats(&goal_feature_scale, 1, "goal feature scale");
    if (!(goal_feature_scale >= 0.0f) || !std::isfinite(goal_feature_scale)) {
      in.fail("corrupt goal feature scale " + std::to_string(goal_feature_scale));
    }
  }
}

ActionScaling ActionScaling::for_scene(const Scene& scene) {
  const KinematicParams& k = scene.kinematics;
  return {0.5 * (k.tau_max - k.tau_min), 0.5 * (k.tau_max + k.tau_min)};
}

}  // namespace uavbench::rl
