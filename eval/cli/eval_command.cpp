// `uavbench eval`: replay a path (or a trained policy's flight) in its scene,
// then fly it with the tilted hexarotor under backstepping and measure how
// well a real vehicle follows it (docs/hexarotor.md, "Tracking run and outputs").
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "eval_options.hpp"
#include "locomotion_eval.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/env/collision_world.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"
#include "uavbench/eval/report/path_tracking_figure.hpp"
#include "uavbench/eval/tracking/path_reference.hpp"
#include "uavbench/eval/tracking/path_tracker.hpp"
#include "uavbench/eval/tracking/tracking_csv.hpp"
#include "uavbench/eval/tracking/vehicle_file.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/training/environment_registry.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"
#include "uavbench/rl/training/policy_rollout.hpp"

namespace uavbench::cli {

std::string policy_file(const EvalOptions& options) {
  const std::string file = (std::filesystem::path(options.policy) / (options.checkpoint + ".bin")).string();
  if (!std::filesystem::exists(file)) {
    throw InputError("--policy " + options.policy + ": no " + options.checkpoint + ".bin there (train with `uavbench train --out DIR`)");
  }
  return file;
}

std::string training_scene(const EvalOptions& options) {
  const std::string run_json = kTrainRunFile.in_out(options.policy).string();
  if (!std::filesystem::exists(run_json)) {
    throw InputError("--policy " + options.policy + ": no " + kTrainRunFile.name + " to take the scene from; give --scene");
  }
  try {
    return nlohmann::json::parse(read_file(run_json)).get<TrainRunRecord>().scene;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(run_json + ": not a training run's record (" + e.what() + "); give --scene");
  }
}

std::string scene_to_fly(const EvalOptions& options) {
  if (!options.scene.empty()) return options.scene;
  if (options.policy.empty()) throw InputError("--scene: required with --path (a path file does not name its scene)");
  return training_scene(options);
}

eval::VehicleConfig vehicle_config(const EvalOptions& options) {
  eval::VehicleConfig vehicle = options.vehicle.empty() ? eval::VehicleConfig{} : eval::load_vehicle_file(options.vehicle);
  if (!options.mode.empty() && !eval::parse_control_mode(options.mode, &vehicle.tracker.mode)) {
    throw InputError("--mode: expected cascade or fully_actuated, got '" + options.mode + "'");
  }
  if (options.start_from_hover) vehicle.tracker.start_from_hover = true;
  return vehicle;
}

namespace {

constexpr double kRadiansToDegrees = 180.0 / 3.14159265358979323846;

// The path to track and, for a randomised scene, how the policy did over
// several sampled starts and goals.
struct Source {
  Path path;
  Goal goal;
  std::vector<EvalEpisode> episodes;
};

// The tracked path is the flight from the scene's nominal start to its
// nominal goal, on a randomised scene too: that is the query the training
// evaluations fly and a planner's cell plans, so a suite's side-by-side
// table compares the same query. A randomised scene's sampled starts and
// goals are scored beside it (`episodes`).
Source path_from_policy(const EvalOptions& options, const Scene& scene) {
  rl::LoadedPolicy policy = rl::load_policy_file(policy_file(options));
  rl::check_uav_policy(policy, policy_file(options));
  UavEnvironment environment(scene);
  Source source;
  const auto fly = [&](const UavState& start, const Goal& goal) {
    return rl::rollout_policy(*policy.agent, policy.info.normalizer, policy.info.action_scaling, environment, start, goal);
  };
  source.goal = scene.goal.nominal();
  source.path = fly(scene.start.nominal(), source.goal).path;
  if (!is_randomised(scene)) return source;
  for (int i = 0; i < options.episodes; ++i) {
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(i);
    environment.reset(seed);
    const rl::PolicyRollout r = fly(environment.state(), environment.goal());
    EvalEpisode episode;
    episode.seed = seed;
    episode.total_return = r.total_return;
    episode.landed = r.success;
    episode.collided = r.collided;
    episode.steps = r.steps;
    source.episodes.push_back(episode);
  }
  return source;
}

// A MuJoCo task has no path: what eval can do there is the training's
// evaluation, on the saved policy (locomotion_eval.hpp).
LocomotionEvalOptions locomotion_options(const EvalOptions& options, const std::string& scene) {
  const auto refuse = [&](bool given, const std::string& flag) {
    if (given) throw InputError(flag + ": for UAV scenes; " + scene + " is a MuJoCo task, which has no path to replay or track");
  };
  refuse(options.policy.empty(), "--path");
  refuse(!options.queries.empty(), "--queries");
  refuse(!options.vehicle.empty(), "--vehicle");
  refuse(!options.mode.empty(), "--mode");
  refuse(options.start_from_hover, "--start-from-hover");
  refuse(options.figure, "--figure");
  LocomotionEvalOptions l;
  l.policy = options.policy;
  l.policy_file = policy_file(options);
  l.scene = scene;
  l.out = options.out;
  if (options.episodes_given) l.episodes = options.episodes;
  if (options.seed_given) l.seed = options.seed;
  return l;
}

int run_eval(const EvalOptions& options) {
  // A scene that is no UAV scene to fly (a MuJoCo task) is evaluated over episodes of its own.
  if (const std::string scene = scene_to_fly(options); !rl::find_environment(scene).capabilities.flyable_scene) {
    return run_locomotion_eval(locomotion_options(options, scene));
  }
  if (!options.queries.empty()) return run_eval_queries(options);
  const Scene scene = load_scene(scene_to_fly(options));
  const eval::VehicleConfig vehicle = vehicle_config(options);
  if (options.episodes < 1) throw InputError("--episodes: must be >= 1");
  // 1. Replay: the path is re-scored by its torques, never by its producer.
  Source source;
  if (!options.path.empty()) {
    source.path = read_path_csv(options.path);
    if (source.path.empty()) throw InputError(options.path + ": the path has no samples");
    check_path_for_scene(source.path, scene, options.path);
    source.goal = scene.goal.nominal();
  } else {
    source = path_from_policy(options, scene);
  }
  const Flight flight = fly(scene, source.path.samples.front().state, source.goal, source.path.torques());
  const double mismatch = max_state_difference(source.path, flight.path);

  // 2. Track the replayed states with the hexarotor.
  const eval::PathReference reference(flight.path);
  create_output_directory(options.out, "--out");
  // Logged once every input has been read, so that bad input stays a one-line error.
  std::cerr << "uavbench eval: scene " << scene.name << ", "
            << (options.path.empty() ? "policy " + options.policy + " (" + options.checkpoint + ".bin)" : "path " + options.path)
            << ", vehicle " << (options.vehicle.empty() ? "default (parameter set A, docs/hexarotor.md)" : options.vehicle) << ", mode "
            << eval::to_string(vehicle.tracker.mode) << ", seed " << options.seed << ", out " << options.out << '\n';

  const CollisionWorld world(scene);
  const eval::PathTracker tracker(vehicle.hexarotor, vehicle.tracker);
  eval::TrackingResult tracking;
  const auto started = std::chrono::steady_clock::now();
  tracker.track(reference, &world, &tracking);
  const double track_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  EvalSummary summary;
  summary.scene = scene.name;
  summary.source = options.path.empty() ? options.policy + "/" + options.checkpoint + ".bin" : options.path;
  summary.total_return = flight.total_return;
  summary.steps = flight.steps;
  summary.landed = flight.success;
  summary.collided = flight.collided;
  summary.collision_steps = flight.collision_steps;
  summary.min_clearance = flight.min_clearance;
  // How far the producer's states are from what its torques fly (0 for an
  // honest path; +infinity, i.e. null, when the lengths differ).
  summary.replay_mismatch = mismatch;
  summary.track_rms_pos = tracking.rms_position_error;
  summary.track_max_pos = tracking.max_position_error;
  summary.track_rms_yaw = tracking.rms_yaw_error;
  summary.track_max_yaw = tracking.max_yaw_error;
  summary.track_saturated_fraction = tracking.saturated_fraction;
  summary.track_tilt_limited_fraction = tracking.tilt_limited_fraction;
  summary.track_max_tilt_deg = tracking.max_tilt * kRadiansToDegrees;
  summary.track_collided = tracking.collided;
  summary.track_collision_ticks = tracking.collision_ticks;
  summary.track_min_clearance = tracking.min_clearance;
  summary.track_reference_collided = tracking.reference_collided;
  summary.track_reference_min_clearance = tracking.reference_min_clearance;
  summary.track_lost = tracking.lost;
  summary.track_duration_s = tracking.duration;
  summary.track_mode = eval::to_string(vehicle.tracker.mode);
  summary.track_wall_s = track_wall_s;
  summary.vehicle = options.vehicle.empty() ? "default" : options.vehicle;
  if (!source.episodes.empty()) {
    int landed = 0, clean = 0;
    double returns = 0.0;
    for (const EvalEpisode& e : source.episodes) {
      landed += e.landed ? 1 : 0;
      clean += e.clean() ? 1 : 0;
      returns += e.total_return;
    }
    summary.episodes = source.episodes;
    summary.landed_rate = static_cast<double>(landed) / static_cast<double>(source.episodes.size());
    summary.clean_rate = static_cast<double>(clean) / static_cast<double>(source.episodes.size());
    summary.mean_return = returns / static_cast<double>(source.episodes.size());
  }

  const std::filesystem::path out(options.out);
  const nlohmann::json summary_json = summary;
  FileBatch outputs;  // the tracking and the summary of it, together
  outputs.add(kEvalTrackingFile.in_out(out).string(), eval::tracking_csv(tracking.series));
  outputs.add(kEvalSummaryFile.in_out(out).string(), cell_file_text(summary_json));
  outputs.commit();
  if (options.figure) {
    // Named by what was flown and where: the output folder's name ("e") says neither.
    report::write_path_tracking_figure(kEvalTrackingFile.in_out(out), out, "tracking_fig7",
                                       "Tracking of " + summary.source + " on " + scene.name);
  }
  std::cout << summary_json.dump() << '\n';
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand(
      "eval", "Replay a path or a trained policy in a scene, track it with the tilted hexarotor, write summary.json and "
              "tracking.csv; a policy of a MuJoCo task: run its deterministic evaluation, write summary.json and episodes.csv");
  auto* policy = command->add_option("--policy", options->policy, "Train directory (uavbench train --out DIR) whose policy to fly");
  auto* path = command->add_option("--path", options->path, "Path CSV with columns t,x,y,z,psi,psi_dot,tau (a rollout trajectory works)");
  policy->excludes(path);
  path->excludes(policy);
  command->add_option("--checkpoint", options->checkpoint, "With --policy: policy (final, default) or best")
      ->check(CLI::IsMember({"policy", "best"}))
      ->needs(policy);
  command->add_option("--scene", options->scene,
                      "Built-in scene name or scene YAML file. Default with --policy: the scene it was trained on (its run.json)");
  command->add_option("--out", options->out, "Output directory for summary.json and tracking.csv")->required();
  command->add_option("--vehicle", options->vehicle,
                      "Vehicle YAML (hexarotor, controller, simulation sections; docs/hexarotor.md). Default: parameter set A, the values shown in docs/hexarotor.md \"Vehicle file\"");
  command->add_option("--mode", options->mode, "Controller mode, overriding the vehicle file: cascade or fully_actuated");
  command->add_flag("--start-from-hover", options->start_from_hover,
                    "Start level and at rest at the path's first point instead of on the reference");
  command->add_flag("--figure", options->figure,
                    "Also draw the paper's Fig. 7 for this path: OUT/tracking_fig7.png and .svg (gnuplot; scripts in OUT/data/)");
  auto* episodes = command->add_option("--episodes", options->episodes,
                      "With --policy on a randomised scene: sampled starts/goals to score beside the tracked nominal one. "
                      "On a MuJoCo task: deterministic episodes (default: the run's eval_episodes)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  auto* queries = command->add_option("--queries", options->queries,
                      "With --policy: a query file (`uavbench queries`); fly and score each query, write "
                      "queries.csv, paths.csv and queries.json to --out (docs/generalisation.md)")
      ->needs(policy);
  command->add_option("--fallback", options->fallback,
                      "With --queries: a planner (NAME[:SECONDS][:KEY=VALUE]..., or A+B as `demos --teacher` reads it) "
                      "that answers where the policy's flight does not land clean, warm-started from the flight where it "
                      "takes a warm start (NLopt); queries.csv says who answered (docs/generalisation.md)")
      ->needs(queries);
  auto* seed = command->add_option("--seed", options->seed,
                      "Seed of the first sampled start/goal (randomised scenes). On a MuJoCo task: the run seed whose "
                      "evaluation starts to fly (default: the run's, so that the result is its evals.csv row). With "
                      "--fallback: query i's planner seeds are drawn from --seed + i")
      ->check(kSeedValidator)->capture_default_str();
  command->callback([&action, options, episodes, seed] {
    options->episodes_given = episodes->count() > 0;
    options->seed_given = seed->count() > 0;
    if (options->policy.empty() == options->path.empty()) throw CLI::ValidationError("eval", "give exactly one of --policy DIR or --path FILE");
    action = [options] { return run_eval(*options); };
  });
}

}  // namespace uavbench::cli
