// HalfCheetah-v4 (docs/mujoco.md, "HalfCheetah"): Gymnasium's
// HalfCheetahEnv with its default arguments, on our model
// mujoco/models/halfcheetah.xml. It never terminates: a cheetah on its back
// can still run, and only the time limit ends an episode.
#include <limits>

#include "builtin_models.hpp"
#include "task_support.hpp"
#include "tasks.hpp"

namespace uavbench::mujoco::detail {
namespace {

// HalfCheetahEnv's defaults (Gymnasium, half_cheetah_v4.py).
constexpr int kFrameSkip = 5;
constexpr double kForwardRewardWeight = 1.0;
constexpr double kControlCostWeight = 0.1;
constexpr double kResetNoiseScale = 0.1;
constexpr int kFirstObservedPosition = 1;
constexpr double kNoVelocityClip = std::numeric_limits<double>::infinity();

class HalfCheetahTask final : public LocomotionTask {
 public:
  std::string name() const override { return "halfcheetah"; }
  std::string gymnasium_id() const override { return "HalfCheetah-v4"; }
  std::string model_xml() const override { return builtin_model_xml("halfcheetah"); }
  int frame_skip() const override { return kFrameSkip; }
  int observation_size() const override { return 17; }  // qpos[1:9], qvel[0:9]

  // Uniform on the positions, Gaussian on the velocities.
  void reset_state(const mjModel& model, mjData& data, std::mt19937_64& random) const override {
    add_uniform_noise(data.qpos, model.nq, kResetNoiseScale, random);
    add_normal_noise(data.qvel, model.nv, kResetNoiseScale, random);
  }

  void observe(const mjModel& model, const mjData& data, double* observation) const override {
    observe_state(model, data, kFirstObservedPosition, kNoVelocityClip, observation);
  }

  double forward_position(const mjModel&, const mjData& data) const override { return data.qpos[0]; }

  RewardTerms reward(const mjModel& model, const mjData&, double forward_velocity,
                     const double* action) const override {
    RewardTerms terms;
    terms.forward = kForwardRewardWeight * forward_velocity;
    terms.control_cost = kControlCostWeight * sum_of_squares(action, model.nu);
    return terms;
  }

  bool terminated(const mjModel&, const mjData&) const override { return false; }
};

}  // namespace

const LocomotionTask& halfcheetah_task() {
  static const HalfCheetahTask task;
  return task;
}

}  // namespace uavbench::mujoco::detail
