// The MuJoCo scenes' names and the locomotion loop's settings
// (locomotion_trainer.hpp): what the trainer, the environment registry and
// the suite read of a mujoco:TASK[-velocity] scene before anything trains.
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/mujoco/locomotion_task.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/locomotion_trainer.hpp"

namespace uavbench::rl {

namespace {

constexpr const char* kPrefix = "mujoco:";
constexpr const char* kVelocitySuffix = "-velocity";

}  // namespace

void LocomotionConfig::declare(Settings& s) {
  s.declare("warmup_steps", &warmup_steps, "uniformly random actions before the policy acts and learns (SB3 zoo: 1e4)",
            0, 100000000);
  s.declare("eval_every_steps", &eval_every_steps, "environment steps between deterministic evaluations", 1,
            100000000);
  s.declare("eval_episodes", &eval_episodes, "deterministic episodes per evaluation", 1, 1000);
  s.declare("checkpoint_every_steps", &checkpoint_every_steps,
            "environment steps between resumable checkpoints (taken at the next episode end)", 1, 100000000);
  s.declare("progress_every_steps", &progress_every_steps, "environment steps between progress lines", 1, 100000000);
  s.declare("buffer_capacity", &buffer_capacity, "replay buffer capacity (SB3: 1e6)", 1, 100000000);
  s.declare("max_episode_steps", &max_episode_steps, "time limit of an episode, bootstrapped (Gymnasium: 1000)", 1,
            1000000);
  s.declare("her", &her, "velocity goals only: hindsight relabelling of the target velocity",
            {"none", "episode", "future", "final"});
  s.declare("her_goals", &her_goals, "m: relabelled copies per transition (Table II: 4)", 0, 64);
}

void check_locomotion_settings(const std::string& agent, const SettingList& settings) {
  Settings loop;
  LocomotionConfig config;
  config.declare(loop);
  apply_settings_to_fresh_agent(loop, agent, settings);
}

// Forwards to the environment registry, for the callers that still ask by kind.
bool is_locomotion_scene(const std::string& scene) { return find_environment(scene).kind == "mujoco"; }

LocomotionScene parse_locomotion_scene(const std::string& scene) {
  if (!is_locomotion_scene(scene)) throw InputError("scene '" + scene + "' is not a MuJoCo task (mujoco:TASK)");
  LocomotionScene parsed;
  parsed.task = scene.substr(std::string(kPrefix).size());
  const std::string suffix = kVelocitySuffix;
  if (parsed.task.size() > suffix.size() && parsed.task.compare(parsed.task.size() - suffix.size(), suffix.size(), suffix) == 0) {
    parsed.velocity_goal = true;
    parsed.task.resize(parsed.task.size() - suffix.size());
  }
  std::string known;
  for (const std::string& name : mujoco::locomotion_task_names()) {
    if (name == parsed.task) return parsed;
    known += (known.empty() ? "" : ", ") + std::string(kPrefix) + name;
  }
  throw InputError("scene '" + scene + "': no such MuJoCo task (known: " + known + ", each also with " + suffix + ")");
}

bool have_mujoco() { return true; }

std::string locomotion_model_xml(const std::string& scene) {
  return mujoco::find_locomotion_task(parse_locomotion_scene(scene).task).model_xml();
}

}  // namespace uavbench::rl
