// Hopper-v4 (docs/mujoco.md, "Hopper"): Gymnasium's HopperEnv with its
// default arguments, on our model mujoco/models/hopper.xml.
#include <limits>

#include "builtin_models.hpp"
#include "task_support.hpp"
#include "tasks.hpp"

namespace uavbench::mujoco::detail {
namespace {

// HopperEnv's defaults (Gymnasium, hopper_v4.py).
constexpr int kFrameSkip = 4;
constexpr double kForwardRewardWeight = 1.0;
constexpr double kControlCostWeight = 1e-3;
constexpr double kHealthyReward = 1.0;
constexpr bool kTerminateWhenUnhealthy = true;
constexpr double kHealthyStateLimit = 100.0;  // |qpos[2:]|, |qvel| < 100
constexpr double kHealthyMinHeight = 0.7;     // 0.7 < z < inf
constexpr double kHealthyAngleLimit = 0.2;    // -0.2 < pitch < 0.2
constexpr double kResetNoiseScale = 5e-3;
constexpr double kVelocityClip = 10.0;        // the observation's qvel only
constexpr int kFirstObservedPosition = 1;     // qpos[0], the distance run, is left out

class HopperTask final : public LocomotionTask {
 public:
  std::string name() const override { return "hopper"; }
  std::string gymnasium_id() const override { return "Hopper-v4"; }
  std::string model_xml() const override { return builtin_model_xml("hopper"); }
  int frame_skip() const override { return kFrameSkip; }
  int observation_size() const override { return 11; }  // qpos[1:6], qvel[0:6]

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
    // Gymnasium pays it when healthy *or* when unhealthy states end the
    // episode: with the default, every step taken is paid.
    terms.healthy = (kTerminateWhenUnhealthy || healthy(model, data)) ? kHealthyReward : 0.0;
    terms.control_cost = kControlCostWeight * sum_of_squares(action, model.nu);
    return terms;
  }

  bool terminated(const mjModel& model, const mjData& data) const override {
    return kTerminateWhenUnhealthy && !healthy(model, data);
  }

 private:
  // Upright, high enough, and nothing but the x and z of the root running
  // away: qpos[2:] and all of qvel within (-100, 100).
  static bool healthy(const mjModel& model, const mjData& data) {
    for (int i = 2; i < model.nq; ++i) {
      if (!strictly_between(data.qpos[i], -kHealthyStateLimit, kHealthyStateLimit)) return false;
    }
    for (int i = 0; i < model.nv; ++i) {
      if (!strictly_between(data.qvel[i], -kHealthyStateLimit, kHealthyStateLimit)) return false;
    }
    const double z = data.qpos[1];
    const double angle = data.qpos[2];
    return strictly_between(z, kHealthyMinHeight, std::numeric_limits<double>::infinity()) &&
           strictly_between(angle, -kHealthyAngleLimit, kHealthyAngleLimit);
  }
};

}  // namespace

const LocomotionTask& hopper_task() {
  static const HopperTask task;
  return task;
}

}  // namespace uavbench::mujoco::detail
