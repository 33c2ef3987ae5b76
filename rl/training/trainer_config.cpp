#include <algorithm>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {

namespace {

// The step loop's settings (the MuJoCo tasks'), after the SB3 zoo's runs.
void declare_step_loop(TrainerConfig& c, Settings& s) {
  c.warmup_steps = 10000;
  c.eval_every = 10000;
  c.checkpoint_every = 50000;
  c.progress_every = 10000;
  s.declare("warmup_steps", &c.warmup_steps,
            "uniformly random actions before the policy acts and learns (SB3 zoo: 1e4)", 0, 100000000);
  s.declare("eval_every_steps", &c.eval_every, "environment steps between deterministic evaluations", 1, 100000000);
  s.declare("eval_episodes", &c.eval_episodes, "deterministic episodes per evaluation", 1, 1000);
  s.declare("checkpoint_every_steps", &c.checkpoint_every,
            "environment steps between resumable checkpoints (taken at the next episode end)", 1, 100000000);
  s.declare("progress_every_steps", &c.progress_every, "environment steps between progress lines", 1, 100000000);
  s.declare("buffer_capacity", &c.buffer_capacity, "replay buffer capacity (SB3: 1e6)", 1, 100000000);
  s.declare("max_episode_steps", &c.max_episode_steps, "time limit of an episode, bootstrapped (Gymnasium: 1000)",
            1, 1000000);
  s.declare("her", &c.her, "velocity goals only: hindsight relabelling of the target velocity",
            {"none", "episode", "future", "final"});
  s.declare("her_goals", &c.her_goals, "m: relabelled copies per transition (Table II: 4)", 0, 64);
}

}  // namespace

void TrainerConfig::declare(Settings& s, LoopDefaults::Unit budget) {
  if (budget == LoopDefaults::Unit::kStep) {
    declare_step_loop(*this, s);
    return;
  }
  s.declare("warmup_steps", &warmup_steps, "uniformly random actions before the policy acts and learns", 0,
            100000000);
  s.declare("eval_every", &eval_every, "K: episodes between deterministic evaluations (evals.csv, best.bin)", 1,
            1000000);
  s.declare("checkpoint_every", &checkpoint_every, "episodes between resumable checkpoints", 1, 1000000);
  s.declare("her", &her, "hindsight relabelling strategy (none: plain replay; episode: the paper's)",
            {"none", "episode", "future", "final"});
  s.declare("her_goals", &her_goals, "m: relabelled copies per transition (Table II: 4)", 0, 64);
  s.declare("her_goal_jitter", &her_goal_jitter,
            "ours: each relabelled goal moves by a uniform offset of up to this much in x and y [m] from the "
            "visited state it was drawn from, so that the critic sees flights passing beside a square; 0: the "
            "visited state itself",
            0.0, 100.0);
  s.declare("buffer_capacity", &buffer_capacity, "replay buffer capacity (Table II: 1e6)", 1, 100000000);
  s.declare("progress_every", &progress_every, "episodes between progress lines", 1, 1000000);
  s.declare("exploring_starts", &exploring_starts,
            "fraction of episodes started at a random obstacle-free (x, y, heading); evaluations keep the scene's start",
            0.0, 1.0);
  s.declare("demo_fraction", &demo_fraction,
            "with --demonstrations: share of each minibatch drawn from the demonstrations' buffer", 0.0, 1.0);
  s.declare("demo_starts", &demo_starts,
            "with --demonstrations: share of the episodes started on a demonstration (reverse curriculum)", 0.0, 1.0);
  s.declare("demo_start_threshold", &demo_start_threshold,
            "with --demonstrations: landing rate from the current start that moves it back", 0.0, 1.0);
  s.declare("demo_start_window", &demo_start_window,
            "with --demonstrations: episodes from the current start the rate is taken over", 1, 1000000);
  s.declare("demo_start_step", &demo_start_step,
            "with --demonstrations: states the start moves back towards the scene's start each time", 1, 1000000);
  s.declare("demo_start_exit_rate", &demo_start_exit_rate,
            "ours, with --demonstrations: the curriculum ends once the episodes from the scene's start land at this "
            "rate over the last demo_start_window of them; 0: only when its start reaches the scene's",
            0.0, 1.0);
  s.declare("demo_start_jitter", &demo_start_jitter,
            "ours, with --demonstrations: a start on the demonstration moves by a uniform offset of up to this much "
            "in x and y [m], so that the final approach is learned from beside the line too; 0: on the line",
            0.0, 100.0);
  s.declare("demo_start_heading_jitter", &demo_start_heading_jitter,
            "ours, with --demonstrations: a start on the demonstration turns by up to this much [rad]; 0: its heading",
            0.0, 3.2);
  s.declare("demo_start_jitter_ramp", &demo_start_jitter_ramp,
            "ours, with --demonstrations: the jitter of a start grows linearly with its distance from the goal, "
            "from none at the goal to the full jitter at this distance [m]; 0: the full jitter everywhere",
            0.0, 1e4);
  s.declare("demo_starts_after", &demo_starts_after,
            "ours, with --demonstrations: share of the episodes still started on the demonstration, at a uniformly "
            "drawn state, once the curriculum is over; 0: every later episode flies from the scene's start",
            0.0, 1.0);
  s.declare("bc_pretrain_updates", &bc_pretrain_updates,
            "ours, with --demonstrations: gradient steps on minibatches of demonstrations alone before the first "
            "episode (the agent's update, its behaviour cloning on every column); counted with the run's updates; "
            "0: none",
            0, 10000000);
  s.declare("demo_dagger_every", &demo_dagger_every,
            "ours, with --demonstrations: every this many episodes from the scene's start that do not land clean, "
            "demo_dagger_teacher plans from a state the episode visited and a clean answer joins the "
            "demonstrations (DAgger); 0: never",
            0, 1000000);
  s.declare_text("demo_dagger_teacher", &demo_dagger_teacher,
                 "ours, with demo_dagger_every: the teacher, as `uavbench demos --teacher` spells it "
                 "(e.g. ompl-sst:1+nlopt-slsqp:1)");
  s.declare("goal_features", &goal_features,
            "ours: s > 0 adds the inputs tanh((x - gx) / s), tanh((y - gy) / s) [m], the position relative to "
            "the goal at the resolution of the landing square's edge; 0: the paper's seven inputs",
            0.0, 100.0);
  s.declare("landing_margin", &landing_margin,
            "ours: the landing square the learner trains towards is this much smaller on every side [m]; "
            "every score uses the scene's own",
            0.0, 10.0);
  s.declare("obstacle_margin", &obstacle_margin,
            "ours: the cylinders the learner trains among are this much wider in radius [m], so that the reward's "
            "penalty band covers the vehicle's body (beside a randomised scene's start box or goal region only as "
            "wide as the scene's checks allow); every score uses the scene's own",
            0.0, 10.0);
  s.declare("landing_bonus", &landing_bonus,
            "ours: the reward c1 the learner is paid inside the landing square, in place of the scene's; "
            "0: the scene's own; demonstrations are planned and every score is taken with the scene's own",
            0.0, 1e6);
  s.declare("landing_centring", &landing_centring,
            "ours: paid to the learner on landing in addition to c1, times 1 - e / w (e: the goal's distance from "
            "the line of flight, w: the square's half-width across it), so that it lands on the centre line "
            "rather than on the edge; 0: the scene's reward; every score is taken with the scene's own",
            0.0, 1e6);
}

Scene training_scene(const Scene& scene, double landing_margin, double obstacle_margin) {
  if (landing_margin <= 0.0 && obstacle_margin <= 0.0) return scene;
  if (landing_margin >= scene.landing.lx || landing_margin >= scene.landing.ly) {
    throw InputError("landing_margin " + format_double(landing_margin) + " leaves no landing square (scene " +
                     scene.name + " has half-widths " + format_double(scene.landing.lx) + " and " +
                     format_double(scene.landing.ly) + ")");
  }
  Scene training = scene;
  if (landing_margin > 0.0) {
    training.landing.lx -= landing_margin;
    training.landing.ly -= landing_margin;
  }
  if (obstacle_margin > 0.0) {
    // A cylinder beside a randomised scene's start box or goal region grows
    // only as far as the scene's checks allow (what validate_scene would
    // refuse, less a micrometre), so that every start and landing square
    // stays clear in training too; where the whole margin fits, the
    // cylinder is exactly `obstacle_margin` wider.
    for (Cylinder& cylinder : training.obstacles) {
      const double room = cylinder_room(scene, cylinder) - 1e-6;
      cylinder.radius = std::max(cylinder.radius, std::min(cylinder.radius + obstacle_margin, room));
    }
    validate_scene(training, "obstacle_margin " + format_double(obstacle_margin) + " on scene " + scene.name);
  }
  return training;
}

Scene learner_scene(const Scene& scene, const TrainerConfig& config) {
  Scene learner = training_scene(scene, config);
  if (config.landing_bonus > 0.0) learner.reward.c1 = config.landing_bonus;
  learner.reward.centring = config.landing_centring;
  return learner;
}

bool trains_on_another_scene(const TrainerConfig& config) {
  return config.landing_margin > 0.0 || config.obstacle_margin > 0.0 || config.landing_bonus > 0.0 ||
         config.landing_centring > 0.0;
}

bool is_demonstration_setting(const std::string& key) { return key.rfind("demo_", 0) == 0; }

bool is_unrecorded_default(const std::string& key, const std::string& value) {
  static const std::set<std::string> kOursOffByDefault = {
      "bc_weight", "learning_rate_half_life", "explore_with_average", "critic_layer_norm",  // agents'
      "her_goal_jitter", "landing_margin", "obstacle_margin", "landing_bonus", "landing_centring", "goal_features",
      "demo_start_exit_rate", "demo_start_jitter", "demo_start_heading_jitter", "demo_starts_after",
      "demo_start_jitter_ramp", "bc_pretrain_updates", "demo_dagger_every"};  // the trainer's
  if (key == "demo_dagger_teacher") return value.empty();  // text: off when empty
  if (kOursOffByDefault.count(key) == 0) return false;
  return value == "false" || (value != "true" && std::strtod(value.c_str(), nullptr) == 0.0);
}

void apply_settings_to_fresh_agent(Settings& loop, const std::string& agent, const SettingList& settings) {
  const AgentRegistry::Entry& entry = AgentRegistry::instance().find(agent);
  const std::unique_ptr<Agent> made = entry.make();
  apply_training_settings(loop, made->settings(), entry.name, entry.defaults);
  apply_training_settings(loop, made->settings(), entry.name, settings);
}

void check_step_loop_settings(const std::string& agent, const SettingList& settings) {
  TrainerConfig config;
  Settings loop;
  config.declare(loop, LoopDefaults::Unit::kStep);
  apply_settings_to_fresh_agent(loop, agent, settings);
}

TrainerConfig resolve_trainer_config(const std::string& agent, const SettingList& settings) {
  TrainerConfig config;
  Settings trainer;
  config.declare(trainer);
  apply_settings_to_fresh_agent(trainer, agent, settings);
  return config;
}

SettingList recorded_agent_settings(const Settings& agent) {
  SettingList recorded;
  for (const auto& [key, value] : agent.values()) {
    if (is_unrecorded_default(key, value)) continue;
    recorded.emplace_back(key, value);
  }
  return recorded;
}

void apply_training_settings(Settings& trainer, Settings& agent, const std::string& agent_name,
                             const SettingList& settings) {
  for (const auto& [key, value] : settings) {
    if (trainer.has(key)) {
      trainer.set(key, value, "train");
    } else if (agent.has(key)) {
      agent.set(key, value, agent_name);
    } else {
      std::string known;
      for (const auto& [name, v] : trainer.values()) known += (known.empty() ? "" : ", ") + name;
      for (const auto& [name, v] : agent.values()) known += ", " + name;
      throw InputError("unknown setting '" + key + "' for agent " + agent_name + " (known: " + known + ")");
    }
  }
}

std::string to_string(TrainStatus status) {
  switch (status) {
    case TrainStatus::kComplete: return "complete";
    case TrainStatus::kInterrupted: return "interrupted";
    case TrainStatus::kDiverged: return "diverged";
  }
  return "complete";
}

}  // namespace uavbench::rl
