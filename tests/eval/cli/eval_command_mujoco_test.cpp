// `uavbench eval --policy` of a MuJoCo run (eval/cli/locomotion_eval.cpp):
// its training's evaluation, episode by episode. Built with the MuJoCo
// tasks only (tests/eval/cli/CMakeLists.txt).
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/mujoco.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/mujoco/velocity_goal.hpp"

namespace uavbench::eval {
namespace {

using testing::CliRun;
using testing::expect_one_line_error;
using testing::run_cli;
using testing::TempDir;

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
