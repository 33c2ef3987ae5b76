// Runs the built `uavbench` program as a user would and checks what it
// prints, writes and exits with.
#include <algorithm>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

using testing::CliRun;
using testing::run_cli;
using testing::TempDir;
using testing::expect_one_line_error;
using testing::line_count;

TEST(CliTest, ZeroTorqueRolloutInEnv1IsThePapersStraightPath) {
  const CliRun r = run_cli("rollout --scene env1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_count(r.out), 1);
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["steps"], 141);
  EXPECT_EQ(summary["landed"], true);
  EXPECT_EQ(summary["clean"], true);
  EXPECT_EQ(summary["collided"], false);
  EXPECT_NEAR(summary["return"].get<double>(), -28.768, 1e-3);
}

TEST(CliTest, RolloutWritesATrajectoryThatIsAValidPath) {
  TempDir dir;
  const std::string actions = dir.write("actions.txt", "# turn a little, then fly straight\n0.3\n0.3\n\n-0.2\n");
  const CliRun r = run_cli("rollout --scene env2 --actions " + actions + " --out " + dir.file("traj.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  const std::string csv = read_file(dir.file("traj.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,z,psi,psi_dot,tau,reward,in_landing,collision");
  EXPECT_EQ(line_count(csv), summary["steps"].get<int>() + 2);  // header + every state
  const Path path = read_path_csv(dir.file("traj.csv"));
  EXPECT_EQ(path.samples[0].tau, 0.3);
  EXPECT_EQ(path.samples[2].tau, -0.2);
  EXPECT_EQ(path.samples[3].tau, 0.0);  // missing torques are 0
  EXPECT_EQ(replay(load_scene("env2"), path).total_return, summary["return"].get<double>());
}

TEST(CliTest, BadActionsFilesAreRefusedAndNothingIsWritten) {
  TempDir dir;
  for (const std::string content : {"0.1\nabc\n", "0.1\nnan\n", "1e999\n", "0.1 0.2\n"}) {
    const std::string actions = dir.write("actions.txt", content);
    const CliRun r = run_cli("rollout --scene env1 --actions " + actions + " --out " + dir.file("traj.csv"));
    expect_one_line_error(r, actions + ":");
    EXPECT_FALSE(std::filesystem::exists(dir.file("traj.csv"))) << content;
  }
  expect_one_line_error(run_cli("rollout --scene env1 --actions " + dir.file("missing.txt")), "missing.txt");
}

TEST(CliTest, BadScenesAreRefusedWithOneLine) {
  TempDir dir;
  const std::string bad = dir.write("bad.yaml", "name: x\nkinematics: {dt: -1}\n");
  expect_one_line_error(run_cli("scene show " + bad), "'kinematics.dt': must be > 0");
  expect_one_line_error(run_cli("rollout --scene " + bad), "'kinematics.dt'");
  expect_one_line_error(run_cli("rollout --scene env7"), "not a built-in scene");
}

TEST(CliTest, UnwritableOutputIsAnErrorNotACrash) {
  // Below a regular file no directory can be made, even by root.
  TempDir dir;
  const std::string file = dir.write("a-file", "");
  expect_one_line_error(run_cli("rollout --scene env1 --out " + file + "/dir/traj.csv"), file + "/dir");
}

TEST(CliTest, BadFlagsAreOneLineErrors) {
  expect_one_line_error(run_cli("rollout"), "--scene is required");
  expect_one_line_error(run_cli("rollout --scene env1 --bogus"), "bogus");
  EXPECT_NE(run_cli("").exit_code, 0);
}

TEST(CliTest, SceneShowPrintsYamlThatLoadsBack) {
  const CliRun r = run_cli("scene show env2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(parse_scene_yaml(r.out, "stdout"), load_scene("env2"));
}

TEST(CliTest, ScenesListsTheBuiltins) {
  const CliRun r = run_cli("scenes");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(line_count(r.out), 6);
  EXPECT_NE(r.out.find("env2b"), std::string::npos);
  EXPECT_NE(r.out.find("env2-random\t9 obstacles, v1 = 2, start x [16.5, 20], y [16.5, 20]"), std::string::npos) << r.out;
}

TEST(CliTest, EveryCommandHasHelp) {
  for (const std::string command : {"", "scenes", "scene", "scene show", "rollout"}) {
    const CliRun r = run_cli(command + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace uavbench
