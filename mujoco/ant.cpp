// Ant-v4 (docs/mujoco.md, "Ant"): Gymnasium's AntEnv with its default
// arguments, on our model mujoco/models/ant.xml. The defaults leave the
// contact forces out (use_contact_forces=False): no contact cost, and 27
// observations instead of 111.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "builtin_models.hpp"
#include "task_support.hpp"
#include "tasks.hpp"

namespace uavbench::mujoco::detail {
namespace {

// AntEnv's defaults (Gymnasium, ant_v4.py).
constexpr int kFrameSkip = 5;
constexpr double kControlCostWeight = 0.5;
constexpr double kHealthyReward = 1.0;
constexpr bool kTerminateWhenUnhealthy = true;
constexpr double kHealthyMinHeight = 0.2;  // 0.2 <= z <= 1, both ends healthy
constexpr double kHealthyMaxHeight = 1.0;
constexpr double kResetNoiseScale = 0.1;
// x and y, the position on the ground, are left out.
constexpr int kFirstObservedPosition = 2;
constexpr double kNoVelocityClip = std::numeric_limits<double>::infinity();

class AntTask final : public LocomotionTask {
 public:
  std::string name() const override { return "ant"; }
  std::string gymnasium_id() const override { return "Ant-v4"; }
  std::string model_xml() const override { return builtin_model_xml("ant"); }
  int frame_skip() const override { return kFrameSkip; }
  int observation_size() const override { return 27; }  // qpos[2:15], qvel[0:14]

  // As in Gymnasium, the noise goes onto the quaternion's four numbers too;
  // the mj_forward after it (Gymnasium's set_state, our reset) normalises
  // the quaternion in qpos.
  void reset_state(const mjModel& model, mjData& data, std::mt19937_64& random) const override {
    add_uniform_noise(data.qpos, model.nq, kResetNoiseScale, random);
    add_normal_noise(data.qvel, model.nv, kResetNoiseScale, random);
  }

  void observe(const mjModel& model, const mjData& data, double* observation) const override {
    observe_state(model, data, kFirstObservedPosition, kNoVelocityClip, observation);
  }

  // Gymnasium's get_body_com("torso")[0]: the torso body frame's position
  // (data.xpos), not its centre of mass, and as mj_step leaves it, computed
  // at the last RK4 stage rather than from the final qpos (docs/mujoco.md,
  // "Ant").
  double forward_position(const mjModel& model, const mjData& data) const override {
    return data.xpos[3 * torso_body(model)];
  }

  RewardTerms reward(const mjModel& model, const mjData& data, double forward_velocity,
                     const double* action) const override {
    RewardTerms terms;
    terms.forward = forward_velocity;  // Ant-v4 has no forward weight
    terms.healthy = (kTerminateWhenUnhealthy || healthy(model, data)) ? kHealthyReward : 0.0;
    terms.control_cost = kControlCostWeight * sum_of_squares(action, model.nu);
    terms.contact_cost = 0.0;  // only with use_contact_forces
    return terms;
  }

  bool terminated(const mjModel& model, const mjData& data) const override {
    return kTerminateWhenUnhealthy && !healthy(model, data);
  }

 private:
  static int torso_body(const mjModel& model) {
    const int id = mj_name2id(&model, mjOBJ_BODY, "torso");
    if (id < 0) throw std::logic_error("ant: the model has no body 'torso'");
    return id;
  }

  // Every qpos and qvel finite, and the torso's height (qpos[2]) in [0.2, 1].
  static bool healthy(const mjModel& model, const mjData& data) {
    for (int i = 0; i < model.nq; ++i) {
      if (!std::isfinite(data.qpos[i])) return false;
    }
    for (int i = 0; i < model.nv; ++i) {
      if (!std::isfinite(data.qvel[i])) return false;
    }
    const double z = data.qpos[2];
    return kHealthyMinHeight <= z && z <= kHealthyMaxHeight;
  }
};

}  // namespace

const LocomotionTask& ant_task() {
  static const AntTask task;
  return task;
}

}  // namespace uavbench::mujoco::detail
