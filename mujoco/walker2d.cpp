// Walker2d-v4 (docs/mujoco.md, "Walker2d"): Gymnasium's Walker2dEnv with
// its default arguments, on our model mujoco/models/walker2d.xml.
#include "builtin_models.hpp"
#include "task_support.hpp"
#include "tasks.hpp"

namespace uavbench::mujoco::detail {
namespace {

// Walker2dEnv's defaults (Gymnasium, walker2d_v4.py).
constexpr int kFrameSkip = 4;
constexpr double kForwardRewardWeight = 1.0;
constexpr double kControlCostWeight = 1e-3;
constexpr double kHealthyReward = 1.0;
constexpr bool kTerminateWhenUnhealthy = true;
constexpr double kHealthyMinHeight = 0.8;  // 0.8 < z < 2
constexpr double kHealthyMaxHeight = 2.0;
constexpr double kHealthyAngleLimit = 1.0;  // -1 < pitch < 1
constexpr double kResetNoiseScale = 5e-3;
constexpr double kVelocityClip = 10.0;
constexpr int kFirstObservedPosition = 1;

class Walker2dTask final : public LocomotionTask {
 public:
  std::string name() const override { return "walker2d"; }
  std::string gymnasium_id() const override { return "Walker2d-v4"; }
  std::string model_xml() const override { return builtin_model_xml("walker2d"); }
  int frame_skip() const override { return kFrameSkip; }
  int observation_size() const override { return 17; }  // qpos[1:9], qvel[0:9]

  void reset_state(const mjModel& model, mjData& data, std::mt19937_64& random) const override {
    add_uniform_noise(data.qpos, model.nq, kResetNoiseScale, random);
    add_uniform_noise(data.qvel, model.nv, kResetNoiseScale, random);
  }

  void observe(const mjModel& model, const mjData& data, double* observation) const override {
    observe_state(model, data, kFirstObservedPosition, kVelocityClip, observation);
  }

  double forward_position(const mjModel&, const mjData& data) const override { return data.qpos[0]; }

  RewardTerms reward(const mjModel& model, const mjData& data, double forward_velocity,
                     const double* action) const override {
    RewardTerms terms;
    terms.forward = kForwardRewardWeight * forward_velocity;
    // Paid when healthy or when unhealthy ends the episode (Gymnasium's rule).
    terms.healthy = (kTerminateWhenUnhealthy || healthy(data)) ? kHealthyReward : 0.0;
    terms.control_cost = kControlCostWeight * sum_of_squares(action, model.nu);
    return terms;
  }

  bool terminated(const mjModel&, const mjData& data) const override {
    return kTerminateWhenUnhealthy && !healthy(data);
  }

 private:
  // Height and pitch only: unlike Hopper, Walker2d-v4 bounds no other state.
  static bool healthy(const mjData& data) {
    return strictly_between(data.qpos[1], kHealthyMinHeight, kHealthyMaxHeight) &&
           strictly_between(data.qpos[2], -kHealthyAngleLimit, kHealthyAngleLimit);
  }
};

}  // namespace

const LocomotionTask& walker2d_task() {
  static const Walker2dTask task;
  return task;
}

}  // namespace uavbench::mujoco::detail
