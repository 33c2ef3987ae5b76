// `uavbench train`: train an agent on a scene (rl/training/trainer.hpp does the work).
#include <csignal>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include "command.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/core/settings_file.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/suite/demonstration_source.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::cli {

namespace {

struct TrainOptions {
  std::string agent;                  // registry name
  std::string scene;                  // built-in name or YAML file
  int episodes = 0;                   // training episodes (with --resume: the new total; 0 keeps the old)
  std::uint64_t steps = 0;            // MuJoCo tasks: environment steps (with --resume: the new total)
  std::optional<std::uint64_t> seed;  // seeds everything of the run
  std::string out;                    // output directory
  std::vector<std::string> config;    // YAML files of settings, applied in order
  std::vector<std::string> set;       // key=value, after the config files
  int threads = 1;                    // math threads
  bool quiet = false;                 // no progress lines
  std::string resume;                 // directory of a run to continue
  bool list_settings = false;         // print the agent's and the loop's tunables and exit
  std::vector<std::string> demonstrations;  // planner:NAME[:SECONDS][:KEY=VALUE]... or path CSVs, learned from
};

// A stop often arrives twice: Ctrl-C, `timeout` and Slurm signal every
// process of the group or step, and the suite's worker passes the same stop
// on to its step. A repeat within kSameStopSeconds of the first is that one
// stop; a later one is someone asking to abort without saving.
constexpr long long kSameStopSeconds = 2;
volatile std::sig_atomic_t g_stop_seen = 0;
timespec g_first_stop_at{};

extern "C" void on_stop_signal(int signal) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  if (!g_stop_seen) {
    g_first_stop_at = now;
    g_stop_seen = 1;
    static const char message[] = "\nuavbench: stopping after this episode and saving a checkpoint "
                                  "(signal again, 2 s or more later, to abort without saving)\n";
    ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
    (void)ignored;
    rl::request_training_stop();
    return;
  }
  const long long since_first_ns =
      (now.tv_sec - g_first_stop_at.tv_sec) * 1000000000LL + (now.tv_nsec - g_first_stop_at.tv_nsec);
  if (since_first_ns < kSameStopSeconds * 1000000000LL) return;
  struct sigaction abort_now;
  std::memset(&abort_now, 0, sizeof abort_now);
  abort_now.sa_handler = SIG_DFL;
  sigemptyset(&abort_now.sa_mask);
  sigaction(signal, &abort_now, nullptr);
  raise(signal);
}

void install_stop_handlers() {
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);  // one handler at a time: SIGINT and SIGTERM share its state
  sigaddset(&action.sa_mask, SIGTERM);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int list_settings(const TrainOptions& options) {
  if (options.agent.empty()) throw InputError("--list-settings needs --agent");
  const rl::AgentRegistry::Entry& entry = rl::AgentRegistry::instance().find(options.agent);
  auto agent = entry.make();
  // With a --scene counted in steps (mujoco:TASK), that loop's tunables.
  const rl::LoopDefaults::Unit budget =
      options.scene.empty() ? rl::LoopDefaults::Unit::kEpisode : rl::find_environment(options.scene).loop.budget;
  const bool in_steps = budget == rl::LoopDefaults::Unit::kStep;
  Settings loop;
  rl::TrainerConfig config;
  config.declare(loop, budget);
  for (const auto& [key, value] : entry.defaults) {
    if (loop.has(key)) loop.set(key, value);
  }
  std::cout << "# " << entry.name << ": " << entry.summary << "\n# training loop"
            << (in_steps ? " (counted in environment steps: the MuJoCo tasks)" : "") << "\n";
  for (const auto& [name, e] : loop.entries()) {
    std::cout << name << ": " << e.get() << "  # " << e.range << " " << e.help << "\n";
  }
  std::cout << "# agent\n";
  for (const auto& [name, e] : agent->settings().entries()) {
    std::cout << name << ": " << e.get() << "  # " << e.range << " " << e.help << "\n";
  }
  return 0;
}

int run_train(const TrainOptions& options) {
  if (options.list_settings) return list_settings(options);
  rl::TrainRequest request;
  request.resume = !options.resume.empty();
  if (request.resume && !options.out.empty() && options.out != options.resume) {
    throw InputError("--resume DIR continues the run in DIR; leave out --out or give the same directory");
  }
  request.out_dir = request.resume ? options.resume : options.out;
  if (!request.resume) {
    if (options.agent.empty()) throw InputError("--agent is required (one of: " + registered_agent_names() + ")");
    if (options.scene.empty()) throw InputError("--scene is required");
    if (rl::find_environment(options.scene).loop.budget == rl::LoopDefaults::Unit::kStep) {
      if (options.episodes != 0) {
        throw InputError("--episodes is for scenes counted in episodes (the UAV scenes); " + options.scene +
                         " trains for --steps");
      }
      if (options.steps == 0) throw InputError("--steps must be a positive number of environment steps");
    } else if (options.episodes <= 0) {
      throw InputError("--episodes must be a positive number");
    }
    if (!options.seed) throw InputError("--seed is required (every run is reproducible from its seed)");
    if (options.out.empty()) throw InputError("--out DIR is required");
  }
  request.agent = options.agent;
  request.scene = options.scene;
  request.episodes = options.episodes;
  request.steps = options.steps;
  request.seed = options.seed.value_or(0);
  request.seed_given = options.seed.has_value();
  for (const std::string& file : options.config) {
    for (auto& setting : read_settings_yaml(file)) request.settings.push_back(std::move(setting));
  }
  for (const std::string& assignment : options.set) {
    std::optional<Setting> setting = split_setting(assignment);
    if (!setting || setting->first.empty()) {
      throw InputError("--set expects key=value, got '" + assignment + "'");
    }
    request.settings.push_back(std::move(*setting));
  }
  request.make_teacher = make_state_teacher;
  request.threads = options.threads;
  request.quiet = options.quiet;
  if (request.resume && !options.demonstrations.empty()) {
    throw InputError("cannot resume with --demonstrations: a resumed run keeps the demonstrations it started with");
  }
  if (!options.demonstrations.empty() && !rl::find_environment(options.scene).capabilities.flyable_scene) {
    throw InputError("--demonstrations are paths of a UAV scene, not of " + options.scene);
  }
  if (!options.demonstrations.empty()) {
    // Planned on the scene the run trains in (its margins included); a
    // library was planned, and is checked, on the scene itself.
    const Scene own = load_scene(options.scene);
    const Scene scene = rl::training_scene(own, rl::resolve_trainer_config(options.agent, request.settings));
    for (const std::string& spec : options.demonstrations) {
      const bool library = rl::parse_demonstration_source(spec).from_library();
      std::vector<rl::DemonstrationInput> demonstrations = make_demonstrations(spec, library ? own : scene, request.seed);
      if (!options.quiet && library) {
        double teacher_s = 0.0;
        for (const rl::DemonstrationInput& d : demonstrations) teacher_s += d.record.planning_time_s;
        std::cerr << "train: demonstrations " << spec << ": " << demonstrations.size() << " clean entries of teacher "
                  << demonstrations.front().record.planner << " (" << teacher_s << " s of planning)\n";
      } else if (!options.quiet && !demonstrations.front().record.planner.empty()) {
        const DemonstrationRecord& record = demonstrations.front().record;
        std::cerr << "train: demonstration " << spec << ": " << record.planner_status << " in "
                  << record.planning_time_s << " s (planner seed " << record.planner_seed << ")\n";
      }
      for (rl::DemonstrationInput& d : demonstrations) request.demonstrations.push_back(std::move(d));
    }
  }
  // The command that reproduces this run, for run.json.
  std::string line = "uavbench train";
  if (request.resume) line += " --resume " + options.resume;
  if (!options.agent.empty()) line += " --agent " + options.agent;
  if (!options.scene.empty()) line += " --scene " + options.scene;
  if (options.episodes > 0) line += " --episodes " + std::to_string(options.episodes);
  if (options.steps > 0) line += " --steps " + std::to_string(options.steps);
  if (options.seed) line += " --seed " + std::to_string(*options.seed);
  if (!options.out.empty()) line += " --out " + options.out;
  for (const auto& file : options.config) line += " --config " + file;
  for (const auto& assignment : options.set) line += " --set " + assignment;
  for (const auto& spec : options.demonstrations) line += " --demonstrations " + spec;
  line += " --threads " + std::to_string(options.threads);
  request.command_line = line;

  install_stop_handlers();
  const rl::TrainResult result = rl::train(request);
  switch (result.status) {
    case rl::TrainStatus::kComplete:
      if (!options.quiet && result.steps_done > 0) {
        std::cerr << "train: done, " << result.steps_done << " steps in " << result.episodes_done
                  << " episodes; last evaluation: mean return " << result.final_return << "; outputs in "
                  << request.out_dir << "\n";
      } else if (!options.quiet) {
        std::cerr << "train: done, " << result.episodes_done << " episodes, " << result.training_successes
                  << " successful; final deterministic path: return " << result.final_return
                  << (result.final_success ? ", lands" : ", misses") << "; outputs in " << request.out_dir << "\n";
      }
      return 0;
    case rl::TrainStatus::kInterrupted:
      std::cerr << "uavbench: " << result.message << "\n";
      return 130;
    case rl::TrainStatus::kDiverged:
      print_error(result.message);
      return 4;
  }
  return 0;
}

}  // namespace

void add_train_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<TrainOptions>();
  // The agents the registry holds when the command line is built (after
  // every registration of the program, made before main()).
  const std::string agents = registered_agent_names();
  CLI::App* command = app.add_subcommand(
      "train", "Train an agent (" + agents + ") on a scene; writes curve.csv, evals.csv, policy.bin, best.bin, path.csv, "
               "run.json into --out");
  command->add_option("--agent", options->agent, "Agent: one of " + agents + " (`uavbench agents` says what each is)");
  command->add_option("--scene", options->scene,
                      "Built-in scene name, scene YAML file, or a MuJoCo task: mujoco:hopper, mujoco:walker2d, "
                      "mujoco:halfcheetah, mujoco:ant (each also -velocity: a target velocity per episode)");
  command->add_option("--episodes", options->episodes,
                      "UAV scenes: training episodes (with --resume: the new total; default keeps the run's own)");
  command->add_option("--steps", options->steps,
                      "MuJoCo tasks: environment steps (with --resume: the new total; default keeps the run's own)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  command->add_option("--seed", options->seed, "Seed of everything random in the run")->check(kSeedValidator);
  command->add_option("--out", options->out, "Output directory (must not hold a run already)");
  command->add_option("--config", options->config, "YAML file of settings (key: value), see --list-settings");
  command->add_option("--set", options->set, "One setting as key=value (after --config); repeatable");
  command->add_option("--threads", options->threads, "Threads of the matrix products (same threads + seed: same run)")
      ->check(CLI::Range(1, 256));
  command->add_flag("--quiet", options->quiet, "No progress lines on stderr");
  command->add_option("--resume", options->resume,
                      "Continue the run in this directory from its last checkpoint (Ctrl-C saves one)");
  command->add_option("--demonstrations", options->demonstrations,
                      "Learn also from this demonstration: planner:NAME[:SECONDS][:KEY=VALUE]... (run on the scene first, with those planner settings), "
                      "library:DIR (every clean entry of a demonstration library, docs/demonstration-library.md) or a path CSV; repeatable (docs/learners.md, \"Demonstrations\")");
  command->add_flag("--list-settings", options->list_settings,
                    "Print the tunables of --agent and of the training loop, with defaults, and exit");
  command->callback([&action, options] { action = [options] { return run_train(*options); }; });
}

}  // namespace uavbench::cli
