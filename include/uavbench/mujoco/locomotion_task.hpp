#pragma once

// One MuJoCo locomotion task in the manner of Gymnasium's -v4 versions of
// Hopper, Walker2d, HalfCheetah and Ant: its model (our own MJCF, compiled
// into the library), and the rules around it: frame skip, reset noise,
// observation, reward terms and termination (docs/mujoco.md).

#include <mujoco/mujoco.h>

#include <random>
#include <string>
#include <vector>

namespace uavbench::mujoco {

// The reward of one control step, by term, so that tests can check each and
// the velocity-goal variant can replace the forward term:
//   reward = forward + healthy - control_cost - contact_cost
struct RewardTerms {
  double forward = 0.0;       // forward_reward_weight * x velocity of the torso
  double healthy = 0.0;       // healthy_reward (0 for HalfCheetah)
  double control_cost = 0.0;  // ctrl_cost_weight * |a|^2, as a positive number
  double contact_cost = 0.0;  // contact_cost_weight * |clipped external forces|^2; 0 where it does not apply
  double total() const { return forward + healthy - control_cost - contact_cost; }
};

class LocomotionTask {
 public:
  virtual ~LocomotionTask() = default;

  virtual std::string name() const = 0;          // "hopper", "walker2d", "halfcheetah", "ant"
  virtual std::string gymnasium_id() const = 0;  // "Hopper-v4", ...: the task it follows
  virtual std::string model_xml() const = 0;     // the MJCF text (mujoco/models/<name>.xml)
  virtual int frame_skip() const = 0;            // physics steps per control step
  virtual int observation_size() const = 0;

  // qpos and qvel of a fresh episode: the model's initial state plus this
  // task's reset noise, drawn from `random` (mj_resetData was just called).
  virtual void reset_state(const mjModel& model, mjData& data, std::mt19937_64& random) const = 0;

  // The observation of the current state into `observation` (observation_size() values).
  virtual void observe(const mjModel& model, const mjData& data, double* observation) const = 0;

  // The coordinate whose change over a control step is the forward velocity.
  virtual double forward_position(const mjModel& model, const mjData& data) const = 0;

  // The terms of one control step's reward, from the state after the step,
  // its forward velocity and the action that was applied (actuator controls).
  virtual RewardTerms reward(const mjModel& model, const mjData& data, double forward_velocity,
                             const double* action) const = 0;

  // Whether the episode ends here for good (fallen, unhealthy): a terminal
  // for the critic. Reaching the time limit is not decided here.
  virtual bool terminated(const mjModel& model, const mjData& data) const = 0;
};

// The four tasks by name; an unknown name is an InputError that lists them.
const LocomotionTask& find_locomotion_task(const std::string& name);
std::vector<std::string> locomotion_task_names();  // sorted

}  // namespace uavbench::mujoco
