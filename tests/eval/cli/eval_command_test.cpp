// Runs `uavbench eval` as a user would and checks the files it writes: on
// UAV scenes (replay and tracking) and on MuJoCo tasks (the evaluation).
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/mujoco.hpp"
#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/eval/report/path_tracking_figure.hpp"
#include "uavbench/eval/tracking/tracking_csv.hpp"
#include "uavbench/mujoco/velocity_goal.hpp"

namespace uavbench::eval {
namespace {

using testing::CliRun;
using testing::expect_one_line_error;
using testing::run_cli;
using testing::TempDir;

TEST(EvalCommandTest, ZeroTorqueEnv1PathGivesSummaryAndTrackingFiles) {
  // The integration check of the issue: env1's straight diagonal, 141 steps.
  TempDir dir;
  ASSERT_EQ(run_cli("rollout --scene env1 --out " + dir.file("traj.csv")).exit_code, 0);
  const CliRun r = run_cli("eval --path " + dir.file("traj.csv") + " --scene env1 --out " + dir.file("eval"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(read_file(dir.file("eval/summary.json")));
  for (const char* key : {"return", "landed", "clean", "collided", "min_clearance", "track_rms_pos", "track_max_pos",
                          "track_rms_yaw", "track_saturated_fraction", "track_collided"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["steps"], 141);
  EXPECT_EQ(summary["landed"], true);  // rollout's and plan's words
  EXPECT_EQ(summary["clean"], true);
  EXPECT_FALSE(summary.contains("success"));
  EXPECT_EQ(summary["collided"], false);
  EXPECT_TRUE(summary["min_clearance"].is_null());  // no obstacles: infinite clearance
  EXPECT_EQ(summary["replay_mismatch"], 0.0);
  constexpr double kStraight = 1e-6;
  EXPECT_LT(summary["track_rms_pos"].get<double>(), kStraight);
  EXPECT_LT(summary["track_rms_yaw"].get<double>(), kStraight);
  EXPECT_EQ(summary["track_collided"], false);
  EXPECT_EQ(nlohmann::json::parse(r.out), summary);  // the same summary on stdout

  const std::string csv = read_file(dir.file("eval/tracking.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), tracking_csv_header());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 706);  // header + 14.1 s at 50 Hz
}

TEST(EvalCommandTest, CollidingEnv2PathIsReportedForPathAndVehicle) {
  TempDir dir;
  ASSERT_EQ(run_cli("rollout --scene env2 --out " + dir.file("traj.csv")).exit_code, 0);
  const CliRun r = run_cli("eval --path " + dir.file("traj.csv") + " --scene env2 --out " + dir.file("eval"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(read_file(dir.file("eval/summary.json")));
  EXPECT_EQ(summary["collided"], true);
  EXPECT_GT(summary["collision_steps"].get<int>(), 0);
  EXPECT_EQ(summary["track_collided"], true);
  EXPECT_EQ(summary["min_clearance"], 0.0);
}

// A two-episode training run on SCENE, then its policy flown by `eval
// --policy DIR EVAL_OPTIONS` and its final path.csv by `eval --path`: the
// two summaries.
struct PolicyAndItsPath {
  nlohmann::json by_policy, by_path;
};
PolicyAndItsPath eval_policy_and_its_final_path(const TempDir& dir, const std::string& scene,
                                                const std::string& eval_options) {
  const CliRun train =
      run_cli("train --agent sacher --scene " + scene + " --episodes 2 --seed 3 --quiet --out " + dir.file("run"));
  EXPECT_EQ(train.exit_code, 0) << train.err;
  const CliRun by_policy = run_cli("eval --policy " + dir.file("run") + " " + eval_options + " --out " + dir.file("a"));
  EXPECT_EQ(by_policy.exit_code, 0) << by_policy.err;
  const CliRun by_path = run_cli("eval --path " + dir.file("run/path.csv") + " --scene " + scene + " --out " + dir.file("b"));
  EXPECT_EQ(by_path.exit_code, 0) << by_path.err;
  return {nlohmann::json::parse(read_file(dir.file("a/summary.json"))),
          nlohmann::json::parse(read_file(dir.file("b/summary.json")))};
}

void expect_same_flight(const nlohmann::json& a, const nlohmann::json& b) {
  EXPECT_EQ(a["return"], b["return"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["track_rms_pos"], b["track_rms_pos"]);
}

TEST(EvalCommandTest, PolicyIsFlownLikeItsTrainingRunsFinalPath) {
  // `eval --policy DIR` flies policy.bin from the scene's start, which is
  // the run's own final path.csv.
  TempDir dir;
  const auto [a, b] = eval_policy_and_its_final_path(dir, "env1", "--scene env1");
  expect_same_flight(a, b);
  EXPECT_EQ(a["source"], dir.file("run") + "/policy.bin");
}

TEST(EvalCommandTest, OnARandomisedSceneTheNominalQueryIsTrackedAndSampledOnesAreScoredBeside) {
  // A planner's cell plans the nominal query and the training run's final
  // path flies it: the tracked path must be that flight, not a sampled one.
  TempDir dir;
  const auto [a, b] = eval_policy_and_its_final_path(dir, "env1-random", "--episodes 3 --seed 5");
  expect_same_flight(a, b);
  ASSERT_EQ(a["episodes"].size(), 3u);
  EXPECT_EQ(a["episodes"][0]["seed"], 5);
  EXPECT_EQ(a["episodes"][2]["seed"], 7);
  EXPECT_FALSE(b.contains("episodes"));
  // The sampled starts differ from the nominal one, so some sampled return does too.
  bool any_differs = false;
  for (const auto& e : a["episodes"]) any_differs = any_differs || e["return"] != a["return"];
  EXPECT_TRUE(any_differs);
}

TEST(EvalCommandTest, FigureFlagDrawsFig7AsPngAndSvg) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  TempDir dir;
  ASSERT_EQ(run_cli("rollout --scene env1 --out " + dir.file("traj.csv")).exit_code, 0);
  const CliRun r = run_cli("eval --path " + dir.file("traj.csv") + " --scene env1 --figure --out " + dir.file("eval"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir.file("eval/tracking_fig7.png")).substr(1, 3), "PNG");
  const std::string svg = read_file(dir.file("eval/tracking_fig7.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // The eight panels: four signals with reference and hexarotor, four errors.
  const std::string script = read_file(dir.file("eval/data/tracking_fig7.svg.gp"));
  std::size_t plots = 0;
  for (std::size_t at = script.find("\nplot "); at != std::string::npos; at = script.find("\nplot ", at + 1)) ++plots;
  EXPECT_EQ(plots, 8u);
  // Titled by what was flown and where, not by the output folder ("Tracking of eval").
  EXPECT_NE(script.find("title 'Tracking of " + dir.file("traj.csv") + " on env1'"), std::string::npos) << script;
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("eval"))) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left: " << entry.path();
  }
}

TEST(EvalCommandTest, FigureOfATableThatIsNotTrackingRefusesWithOneLine) {
  TempDir dir;
  std::ofstream(dir.file("tracking.csv")) << "t,x\n0,1\n";
  EXPECT_THROW(report::write_path_tracking_figure(dir.file("tracking.csv"), dir.file("f"), "fig", "t"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("f/fig.png")));
}

TEST(EvalCommandTest, BadInputIsOneLineError) {
  TempDir dir;
  std::ofstream(dir.file("bad.yaml")) << "hexarotor: {mass: -2}\n";
  ASSERT_EQ(run_cli("rollout --scene env1 --out " + dir.file("traj.csv")).exit_code, 0);
  struct Case {
    std::string arguments, expected;
  };
  const Case cases[] = {
      {"eval --path /nonexistent.csv --scene env1 --out " + dir.file("o"), "/nonexistent.csv"},
      {"eval --path " + dir.file("traj.csv") + " --scene nowhere --out " + dir.file("o"), "nowhere"},
      {"eval --path " + dir.file("traj.csv") + " --scene env1 --out " + dir.file("o") + " --vehicle " + dir.file("bad.yaml"),
       "field 'hexarotor.mass'"},
      {"eval --path " + dir.file("traj.csv") + " --scene env1 --out " + dir.file("o") + " --mode upside_down", "--mode"},
      {"eval --scene env1 --out " + dir.file("o"), "--policy"},
      {"eval --policy " + dir.file("no-run") + " --scene env1 --out " + dir.file("o"), "policy.bin"},
      // --checkpoint picks one of a training run's policies; beside --path it would be ignored.
      {"eval --path " + dir.file("traj.csv") + " --scene env1 --checkpoint best --out " + dir.file("o"), "--checkpoint"},
      // --out where a file is.
      {"eval --path " + dir.file("traj.csv") + " --scene env1 --out " + dir.file("traj.csv"), "--out"},
  };
  for (const Case& c : cases) {
    const CliRun r = run_cli(c.arguments);
    EXPECT_NE(r.exit_code, 0) << c.arguments;
    EXPECT_EQ(r.out, "") << c.arguments;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.arguments << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.arguments << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/summary.json")));
}

// A short MuJoCo run (tiny networks, 100-step episodes, evaluations of 3
// episodes at steps 400 and 800) into DIR/run.
void train_mujoco(const TempDir& dir, const std::string& scene) {
  const CliRun train = run_cli("train --agent sac --scene " + scene + " --steps 1000 --seed 5 --quiet --out " +
                               dir.file("run") +
                               " --set hidden_units=16 --set batch_size=16 --set warmup_steps=150"
                               " --set eval_every_steps=400 --set eval_episodes=3 --set max_episode_steps=100"
                               " --set checkpoint_every_steps=200 --set buffer_capacity=20000");
  ASSERT_EQ(train.exit_code, 0) << train.err;
}

// train_mujoco, then `eval --policy DIR/run EVAL_OPTIONS --out DIR/a`: the
// summary.json it writes, checked to be what it prints.
nlohmann::json train_and_evaluate(const TempDir& dir, const std::string& scene, const std::string& eval_options) {
  train_mujoco(dir, scene);
  const CliRun r = run_cli("eval --policy " + dir.file("run") + " " + eval_options + " --out " + dir.file("a"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  const auto summary = nlohmann::json::parse(read_file(dir.file("a/summary.json")));
  EXPECT_EQ(nlohmann::json::parse(r.out), summary);
  return summary;
}

TEST(EvalCommandTest, OnAMujocoTaskAPolicyRunsItsTrainingsEvaluationEpisodeByEpisode) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  TempDir dir;
  const auto summary = train_and_evaluate(dir, "mujoco:hopper", "--checkpoint best");
  ASSERT_FALSE(HasFailure());
  const auto run = nlohmann::json::parse(read_file(dir.file("run/run.json")));
  // best.bin is the policy of the best evaluation: the same starts give its numbers exactly.
  EXPECT_EQ(summary["mean_return"].get<double>(), run["locomotion"]["best_eval_return"].get<double>());
  EXPECT_EQ(summary["scene"], "mujoco:hopper");
  EXPECT_EQ(summary["seed"], 5);
  EXPECT_EQ(summary["episodes"], 3);
  EXPECT_EQ(summary["max_episode_steps"], 100);
  const CsvTable evals = CsvTable::read(dir.file("run/evals.csv"));
  std::size_t best = 0;
  for (std::size_t i = 1; i < evals.rows(); ++i) {
    if (evals.number(i, "mean_return") > evals.number(best, "mean_return")) best = i;
  }
  EXPECT_EQ(summary["mean_steps"].get<double>(), evals.number(best, "mean_steps"));
  EXPECT_EQ(summary["min_return"].get<double>(), evals.number(best, "min_return"));

  // Episode by episode: a fall ends an episode before the time limit, and only a fall.
  const CsvTable episodes = CsvTable::read(dir.file("a/episodes.csv"));
  ASSERT_EQ(episodes.rows(), 3u);
  EXPECT_FALSE(episodes.has_column("goal"));
  double sum = 0.0;
  int falls = 0;
  for (std::size_t i = 0; i < episodes.rows(); ++i) {
    EXPECT_EQ(episodes.number(i, "episode"), static_cast<double>(i));
    EXPECT_EQ(episodes.number(i, "terminated") == 1.0, episodes.number(i, "steps") < 100.0) << i;
    sum += episodes.number(i, "episode_return");
    falls += episodes.number(i, "terminated") == 1.0 ? 1 : 0;
  }
  EXPECT_NEAR(sum / 3.0, summary["mean_return"].get<double>(), 1e-9);
  EXPECT_EQ(summary["terminated_episodes"], falls);

  // Other starts, other returns.
  ASSERT_EQ(run_cli("eval --policy " + dir.file("run") + " --checkpoint best --seed 6 --out " + dir.file("b")).exit_code, 0);
  const auto other = nlohmann::json::parse(read_file(dir.file("b/summary.json")));
  EXPECT_EQ(other["seed"], 6);
  EXPECT_NE(other["mean_return"], summary["mean_return"]);
}

TEST(EvalCommandTest, OnAVelocityGoalTheTargetsAreSpreadOverTheRange) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  TempDir dir;
  const auto summary = train_and_evaluate(dir, "mujoco:halfcheetah-velocity", "--episodes 4");
  ASSERT_FALSE(HasFailure());
  EXPECT_EQ(summary["episodes"], 4);
  const CsvTable episodes = CsvTable::read(dir.file("a/episodes.csv"));
  ASSERT_EQ(episodes.rows(), 4u);
  const mujoco::VelocityGoalRange range = mujoco::velocity_goal_range("halfcheetah");
  double error = 0.0;
  for (std::size_t i = 0; i < episodes.rows(); ++i) {
    EXPECT_DOUBLE_EQ(episodes.number(i, "goal"), range.low + (range.high - range.low) * (i + 0.5) / 4.0);
    EXPECT_EQ(episodes.number(i, "steps"), 100.0);  // HalfCheetah never falls
    // A mean of |v - v*| is at least |mean v - v*|.
    EXPECT_GE(episodes.number(i, "velocity_error") + 1e-12,
              std::abs(episodes.number(i, "mean_velocity") - episodes.number(i, "goal")));
    error += episodes.number(i, "velocity_error");
  }
  EXPECT_NEAR(summary["velocity_error"].get<double>(), error / 4.0, 1e-9);  // equal-length episodes
}

TEST(EvalCommandTest, OnAMujocoTaskWhatIsForPathsIsOneLineError) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  TempDir dir;
  ASSERT_NO_FATAL_FAILURE(train_mujoco(dir, "mujoco:hopper"));
  ASSERT_EQ(run_cli("rollout --scene env1 --out " + dir.file("traj.csv")).exit_code, 0);
  const std::string policy = "eval --policy " + dir.file("run") + " --out " + dir.file("o");
  struct Case {
    std::string arguments, expected;
  };
  const Case cases[] = {
      {policy + " --vehicle whatever.yaml", "--vehicle: for UAV scenes; mujoco:hopper is a MuJoCo task"},
      {policy + " --figure", "--figure"},
      {policy + " --mode cascade", "--mode"},
      {policy + " --start-from-hover", "--start-from-hover"},
      {policy + " --queries q.csv", "--queries"},
      {"eval --path " + dir.file("traj.csv") + " --scene mujoco:hopper --out " + dir.file("o"), "--path"},
      // Hopper's policy (11 observations, 3 actions) on Ant (27, 8).
      {policy + " --scene mujoco:ant", "cannot run mujoco:ant (27 and 8)"},
      {policy + " --scene mujoco:hopper-velocity", "cannot run mujoco:hopper-velocity (12 and 3)"},
      {policy + " --scene mujoco:robot", "no such MuJoCo task"},
      {policy + " --episodes 0", "--episodes"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    expect_one_line_error(run_cli(c.arguments), c.expected);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/summary.json")));
}

}  // namespace
}  // namespace uavbench::eval
