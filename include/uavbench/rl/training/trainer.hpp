#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/settings.hpp"
#include "uavbench/core/settings_file.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/rl/training/environment_registry.hpp"

namespace uavbench::rl {

// Tunables of the training loop (not of an agent): set by the same
// --set/--config as the agent's, told apart by name. A run counted in
// episodes (the UAV scenes) declares them under the names and defaults
// below; one counted in environment steps (the MuJoCo tasks) declares the
// few its loop reads under names that say so (eval_every_steps, ...) with
// the SB3 zoo's defaults (declare()).
struct TrainerConfig {
  int warmup_steps = 1000;     // uniformly random actions first (SB3's learning_starts); no updates before
  int eval_every = 25;         // K: deterministic evaluation every K episodes -> evals.csv, best.bin
  int checkpoint_every = 100;  // episodes between resumable checkpoints (training_state.bin, policy.bin)
  std::string her = "none";    // HER strategy: none, episode (the paper's), future, final
  int her_goals = 4;           // m: relabelled copies per transition (Table II: 4)
  // Ours, off by default: relabelled goals moved by up to this much [m] in x
  // and y from the visited state (HindsightRelabeller, docs/learners.md,
  // "Goal jitter").
  double her_goal_jitter = 0.0;
  int buffer_capacity = 1000000;  // Table II: 1e6
  int progress_every = 10;     // episodes between progress lines on stderr
  // Fraction of episodes started from a uniformly drawn obstacle-free (x, y)
  // and heading at the start altitude instead of the scene's start (0: the
  // paper's experiments; its Algorithm 1 draws s_0 at random). Evaluations
  // always fly from the scene's start.
  double exploring_starts = 0.0;
  // Demonstrations (docs/learners.md, "Demonstrations"); read only when the
  // run has some, and recorded (training_state.bin, run.json) only then.
  double demo_fraction = 0.25;        // share of each minibatch drawn from the demonstrations
  double demo_starts = 0.5;           // share of the episodes started on a demonstration
  double demo_start_threshold = 0.5;  // clean-landing rate that moves the start back
  int demo_start_window = 20;         // episodes the rate is taken over
  int demo_start_step = 10;           // states the start moves back each time
  // Ours, off by default: landing rate of the episodes from the scene's
  // start that ends the curriculum before its start has got there.
  double demo_start_exit_rate = 0.0;
  // Ours, off by default (docs/learners.md, "Jittered starts"): a start on
  // the demonstration moved by up to this much [m] in x and y and [rad] in
  // heading, and the share of the episodes still started on it (from a
  // uniformly drawn state) once the curriculum is over.
  double demo_start_jitter = 0.0;
  double demo_start_heading_jitter = 0.0;
  double demo_starts_after = 0.0;
  double demo_start_jitter_ramp = 0.0;  // [m]: the jitter grows from 0 at the goal to full here; 0: full everywhere
  // Ours, off by default: gradient steps on demonstrations alone before the
  // first episode (a behaviour-cloning start, as MPNet-like students have).
  int bc_pretrain_updates = 0;
  // Ours, off by default (docs/learners.md, "Teachers at scale"): every this many
  // episodes flown from the scene's start that do not land clean, the
  // teacher demo_dagger_teacher (a `uavbench demos --teacher` spec) plans
  // from a state the episode visited to its goal, and a clean answer joins
  // the demonstrations (Ross et al. 2011). 0: never.
  int demo_dagger_every = 0;
  std::string demo_dagger_teacher;
  // Ours, off by default (docs/learners.md, "Landing margin"): the training
  // environment's landing square is this much smaller on every side [m].
  // Evaluations, the final path and every score use the scene's own square.
  double landing_margin = 0.0;
  // Ours, off by default (docs/learners.md, "Obstacle margin"): the
  // training environment's cylinders are this much wider [m]; every score
  // uses the scene's own.
  double obstacle_margin = 0.0;
  // Ours, off by default (docs/learners.md, "Landing bonus"): the reward c1
  // the learner is paid in the landing square, in place of the scene's.
  // A miss beside the square costs the scene's return only about 11 (c1 is
  // 10), too small a gap for the critic to resolve early in training.
  // Planners, evaluations and every score keep the scene's own reward.
  double landing_bonus = 0.0;
  // Ours, off by default (docs/learners.md, "Landing centring"): paid to the
  // learner on landing in addition to c1, times reward_terms'
  // landing_centring(). Inside the square the scene's reward is flat (its
  // shaping differs by less than 1e-4 across it), so nothing tells the
  // critic which side the edge is on.
  double landing_centring = 0.0;
  double goal_features = 0.0;  // ObservationNormalizer::goal_feature_scale; 0: the paper's observation
  // Counted in steps only.
  int eval_episodes = 10;        // deterministic episodes per evaluation
  int max_episode_steps = 1000;  // the time limit (Gymnasium's TimeLimit), bootstrapped

  // Declares the settings of a loop whose budget counts `budget`; for
  // steps it first sets the step loop's defaults (warmup_steps 10000,
  // eval_every_steps 10000, checkpoint_every_steps 50000,
  // progress_every_steps 10000).
  void declare(Settings& settings, LoopDefaults::Unit budget = LoopDefaults::Unit::kEpisode);
};

// The scene a run trains in: `scene` with its landing square shrunk by
// `landing_margin` on every side and its cylinders widened by
// `obstacle_margin` (the scene itself at 0, 0). A margin that leaves no
// square, or cylinders that then cover the start or the landing square, is
// an InputError.
Scene training_scene(const Scene& scene, double landing_margin, double obstacle_margin = 0.0);
inline Scene training_scene(const Scene& scene, const TrainerConfig& config) {
  return training_scene(scene, config.landing_margin, config.obstacle_margin);
}
// The scene the learner's environment rewards: training_scene() with
// `landing_bonus` as its c1 when it is set and `landing_centring` as its
// centring pay. Demonstrations are planned on training_scene() (its
// geometry, the scene's reward) and replayed here.
Scene learner_scene(const Scene& scene, const TrainerConfig& config);
// Whether the learner trains in another scene than the one it is scored in.
bool trains_on_another_scene(const TrainerConfig& config);

// The training loop's settings as `settings` leave them for `agent` (its
// registry defaults first): what the CLI needs to plan a demonstration on
// the scene the run will train in.
TrainerConfig resolve_trainer_config(const std::string& agent, const SettingList& settings);

// Whether `key` is one of the demonstration settings above, which a run
// without demonstrations leaves out of what it records.
bool is_demonstration_setting(const std::string& key);

// Whether `key` = `value` is one of our additions to the paper at its
// default, off (0 or false), which a run leaves out of what it records, so that a
// run without it writes the files it wrote before the setting existed (a
// missing setting loads as its default). One list for the trainer's
// settings and the agents'.
bool is_unrecorded_default(const std::string& key, const std::string& value);

// A setting goes to the training loop when `trainer` declares the key, else
// to the agent; an unknown key is an InputError listing every known one.
void apply_training_settings(Settings& trainer, Settings& agent, const std::string& agent_name,
                             const SettingList& settings);

// check_training_settings() for a run counted in environment steps.
void check_step_loop_settings(const std::string& agent, const SettingList& settings);

// What every loop (UAV scenes, MuJoCo tasks) does to check a run's settings
// before it trains: a fresh `agent` from the registry takes its registry
// defaults, then `settings`, through `loop` (a loop's declared tunables).
// Throws the InputError train() would.
void apply_settings_to_fresh_agent(Settings& loop, const std::string& agent, const SettingList& settings);

// The agent's settings as a run records them (policy files, run.json):
// all but is_unrecorded_default() ones.
SettingList recorded_agent_settings(const Settings& agent);

// A demonstration handed to the trainer: the caller (CLI or suite) loaded
// the path or ran the planner, since rl never sees a planner
// (docs/layout.md). `record` carries the source and, for a planner, its
// name, settings, status and time; the trainer adds the replay's numbers.
// A library (`library:DIR`) hands in one input per clean entry, all with
// the library's spec, each with the goal of its own query.
struct DemonstrationInput {
  std::string spec;  // as given to --demonstrations
  Path path;
  DemonstrationRecord record;
  std::optional<Goal> goal;  // the goal the path flies to; none: the scene's nominal goal
};

// A teacher that answers from any state (DAgger, demo_dagger_every): the
// caller (CLI or suite) makes it from a planner, since rl never sees one.
struct TeacherLabel {
  Path path;  // a clean answer, or empty when the teacher found none
  double planning_time_s = 0.0;
};
using StateTeacher = std::function<TeacherLabel(const UavState& from, const Goal& goal, std::uint64_t seed)>;
// Makes the teacher that `spec` names on `scene`; InputError for a bad spec.
using StateTeacherFactory = std::function<StateTeacher(const std::string& spec, const Scene& scene)>;

// One `uavbench train` run.
struct TrainRequest {
  std::string agent;   // registry name (agent_registry.hpp)
  std::string scene;   // built-in name or YAML file, or another kind's scene (environment_registry.hpp)
  int episodes = 0;
  std::uint64_t steps = 0;  // a scene counted in steps (mujoco:TASK): environment steps (with --resume: the new total, 0 keeps)
  std::uint64_t seed = 0;
  std::string out_dir;
  // --config then --set, applied after the registry entry's defaults; each
  // key goes to the trainer or the agent, whichever declares it.
  SettingList settings;
  int threads = 1;     // math threads (math_backend.hpp)
  bool quiet = false;  // no progress lines
  // Continue the run saved in out_dir (training_state.bin) up to `episodes`
  // (0: the episodes it was started with). agent/scene/seed may be left
  // empty/0; when given they must match the saved run.
  bool resume = false;
  bool seed_given = false;
  std::string command_line;  // for run.json
  // Replayed into their own buffer before the first episode; a resumed run
  // keeps the ones it was started with (giving any is refused).
  std::vector<DemonstrationInput> demonstrations;
  // Makes the DAgger teacher of demo_dagger_teacher (fresh and resumed runs
  // alike); without one, demo_dagger_every is refused.
  StateTeacherFactory make_teacher;
};

enum class TrainStatus { kComplete, kInterrupted, kDiverged };
std::string to_string(TrainStatus status);

struct TrainResult {
  TrainStatus status = TrainStatus::kComplete;
  int episodes_done = 0;
  std::uint64_t steps_done = 0;  // environment steps (MuJoCo runs report these)
  int training_successes = 0;
  double final_return = 0.0;  // of path.csv, the final deterministic rollout
  bool final_success = false;
  std::string message;  // one line for the user when not complete
};

// The off-policy loop of Algorithm 1, once for every agent and every
// environment kind (rl/training/off_policy_loop.cpp): for each episode, fly it with
// the stochastic policy (random actions during warm-up), storing it through
// the HER relabeller; update after every episode (the UAV scenes: as many
// gradient steps as it had environment steps) or after every step (the
// MuJoCo tasks, docs/mujoco.md: one), as the environment's registry entry
// says; evaluate every K episodes or steps. Its outputs are written by training_log.hpp (curve.csv,
// evals.csv, progress), training_state.hpp (--resume) and
// core/cell_files.hpp (run.json); resume_check.hpp refuses bad requests.
// Writes into out_dir: curve.csv, evals.csv, policy.bin, best.bin,
// path.csv, run.json (docs/cli.md, "What each command writes") and training_state.bin
// (for --resume). Same seed and thread count give the same curve.csv
// (apart from its wall_s column, which is measured time).
//
// Throws InputError for bad requests, before any work.
TrainResult train(const TrainRequest& request);

// Throws the InputError that train() would for `settings` (an unknown key,
// a value out of range) with `agent`, without training: what a suite file
// checks before it runs any cell.
void check_training_settings(const std::string& agent, const SettingList& settings);

// Asks a running train() to stop after the current episode, saving a
// checkpoint first. Async-signal-safe: call it from SIGINT/SIGTERM handlers.
void request_training_stop();
void clear_training_stop();
bool training_stop_requested();

}  // namespace uavbench::rl
