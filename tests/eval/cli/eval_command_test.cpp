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

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/eval/report/path_tracking_figure.hpp"
#include "uavbench/eval/tracking/tracking_csv.hpp"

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

}  // namespace
}  // namespace uavbench::eval
