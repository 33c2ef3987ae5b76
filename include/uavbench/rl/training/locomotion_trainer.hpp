#pragma once

// `uavbench train --scene mujoco:TASK`: the off-policy loop
// (rl/training/off_policy_loop.hpp, the UAV scenes' too) on a MuJoCo locomotion task
// (docs/mujoco.md), set as Stable-Baselines3's and the SB3 zoo's MuJoCo
// runs are rather than as the paper's UAV runs: one
// gradient step after every environment step (after the warm-up), a budget
// of environment steps, evaluations every `eval_every_steps` over
// `eval_episodes` deterministic episodes. A task's termination is a
// terminal for the critic; the time limit is not (the target bootstraps).
//
// Scenes: mujoco:hopper, mujoco:walker2d, mujoco:halfcheetah, mujoco:ant,
// and each with "-velocity": the velocity-goal variant
// (mujoco/velocity_goal.hpp), whose HER relabels the target velocity. On a
// task without a goal HER has nothing to relabel: sacher trains as sac and
// says so.

#include <optional>
#include <string>

#include "uavbench/core/settings.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {

// Tunables of this loop (not of an agent), set by --set like the UAV loop's.
struct LocomotionConfig {
  int warmup_steps = 10000;          // uniformly random actions first (the SB3 zoo's learning_starts)
  int eval_every_steps = 10000;      // environment steps between evaluations
  int eval_episodes = 10;            // deterministic episodes per evaluation
  int checkpoint_every_steps = 50000;  // at the first episode end after this many steps
  int progress_every_steps = 10000;
  int buffer_capacity = 1000000;
  int max_episode_steps = 1000;      // the time limit (Gymnasium's TimeLimit)
  std::string her = "none";          // velocity goals only: none, episode (the paper's), future, final
  int her_goals = 4;

  void declare(Settings& settings);
};

// What check_training_settings() (trainer.hpp) is for the UAV loop: the
// InputError train_locomotion() would throw for `settings` with `agent`.
void check_locomotion_settings(const std::string& agent, const SettingList& settings);

// A MuJoCo scene name: "mujoco:TASK" or "mujoco:TASK-velocity".
struct LocomotionScene {
  std::string task;
  bool velocity_goal = false;
};
bool is_locomotion_scene(const std::string& scene);
// Whether this build has the MuJoCo tasks (CMake's UAVBENCH_MUJOCO); without
// them every mujoco:TASK scene is refused with one line saying so.
bool have_mujoco();
LocomotionScene parse_locomotion_scene(const std::string& scene);  // InputError naming the tasks
// The MJCF text of the scene's task: what a suite's cell digests, since a
// new build may change the model built into the program.
std::string locomotion_model_xml(const std::string& scene);

// Called by train() for a MuJoCo scene; request.steps is the budget
// (request.episodes must be 0). Same seed and threads: the same curve.csv,
// evals.csv and policy files, resumed or not.
TrainResult train_locomotion(const TrainRequest& request);

}  // namespace uavbench::rl
