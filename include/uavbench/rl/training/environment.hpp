#pragma once

// What the training loop knows of a task: one environment interface for the
// UAV scene (rl/training/uav_task.hpp) and every MuJoCo task (rl/training/mujoco_task.hpp), in
// the manner of Gymnasium's Env and, for a task with goals, its GoalEnv
// (what SB3's HerReplayBuffer relabels through). The agent's observation and
// action are flat float vectors; actions are in [-1, 1]^action_size() and
// the task maps them onto its own controls.
//
// A step reports termination (the task ended the episode: a terminal for
// the critic) apart from truncation (a time limit: the target bootstraps),
// and a few named numbers of its own (info) for the logs and, on a task
// with goals, for compute_reward() and compute_terminated().

#include <cstdint>
#include <string>
#include <vector>

namespace uavbench::rl {

struct EnvironmentStep {
  double reward = 0.0;
  bool terminated = false;  // ended by the task: a terminal for the critic
  bool truncated = false;   // ended by the time limit: bootstrapped, not a terminal
};

class GoalEnvironment;

class Environment {
 public:
  virtual ~Environment() = default;

  virtual int observation_size() const = 0;  // what the agent sees
  virtual int action_size() const = 0;
  // Bounds of every action component the agent gives (it acts in these).
  virtual double action_low() const { return -1.0; }
  virtual double action_high() const { return 1.0; }

  // Starts an episode whose randomness comes from `seed` alone: the same
  // seed gives the same episode to the bit.
  virtual void reset(std::uint64_t seed, float* observation) = 0;
  // One step; `observation` receives the next one and `info` info_size()
  // values named by info_names().
  virtual EnvironmentStep step(const float* action, float* observation, double* info) = 0;

  virtual std::vector<std::string> info_names() const { return {}; }
  int info_size() const { return static_cast<int>(info_names().size()); }
  // What the reported return of an episode counts before its first step:
  // the paper's R counts the reward of the start state (rl/training/uav_task.hpp);
  // Gymnasium's returns start at 0.
  virtual double start_reward() const { return 0.0; }

  // This task's goal-conditioned form, or nullptr where it has no goals.
  virtual GoalEnvironment* goals() { return nullptr; }
  virtual const GoalEnvironment* goals() const { return nullptr; }
};

// A task with goals (Gymnasium's GoalEnv): the agent's observation is the
// task's goal-free state joined with the desired goal, every step achieves
// a goal, and reward and termination are functions of (achieved goal,
// desired goal, info) that relabelling calls with other desired goals.
class GoalEnvironment {
 public:
  virtual ~GoalEnvironment() = default;

  virtual int goal_size() const = 0;
  virtual int state_size() const = 0;  // the goal-free state observe() reads

  // The agent's observation of goal-free state `state` towards `goal`.
  virtual void observe(const double* state, const double* goal, float* observation) const = 0;

  // The state the last reset or step reached, its achieved goal, and the
  // goal of the episode in flight.
  virtual void current_state(double* state) const = 0;
  virtual void achieved_goal(double* goal) const = 0;
  virtual void desired_goal(double* goal) const = 0;
  // Makes `goal` the desired goal of the episode just reset (the loop and
  // the evaluation draw goals of their own: a velocity target per episode, a
  // query's landing square); `observation` receives the observation towards it.
  virtual void set_desired_goal(const double* goal, float* observation) = 0;

  // The desired goal of a training episode, drawn from `seed` alone, for a
  // task whose reset draws none (a velocity target); false: the episode
  // keeps the goal its reset gave (the UAV scene draws its own).
  virtual bool draw_training_goal(std::uint64_t /*seed*/, double* /*goal*/) const { return false; }
  // The desired goals of an evaluation's `episodes` episodes (goal_size()
  // values each), or none: each keeps the goal its reset gives.
  virtual std::vector<std::vector<double>> evaluation_goals(int /*episodes*/) const { return {}; }

  // Whether the start of an episode has an achieved goal of its own (a
  // position does; a velocity is measured over a step, so it does not).
  // Relabelling draws from the start's goal too when it has one.
  virtual bool start_achieves_goal() const = 0;

  // The reward and termination of a step that achieved `achieved` with the
  // step's `info` (Environment::info_names()), had `desired` been the goal.
  virtual double compute_reward(const double* achieved, const double* desired, const double* info) const = 0;
  virtual bool compute_terminated(const double* achieved, const double* desired, const double* info) const = 0;
};

}  // namespace uavbench::rl
