// Input a hostile or careless user gives: each case once crashed, printed
// a wrong result or half-wrote its output (issue 15). Each must now be one
// line and exit 2, or do the right thing.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::expect_one_line_error;
using testing::run_cli;
using testing::TempDir;

TEST(HostileInputTest, AnUnknownCommandIsNamed) {
  expect_one_line_error(run_cli("fly --scene env1"), "unknown command 'fly'");
}

TEST(HostileInputTest, AnEndlessFileIsRefusedAtTheSizeLimit) {
  expect_one_line_error(run_cli("rollout --scene /dev/zero"), "/dev/zero: larger than the limit");
  expect_one_line_error(run_cli("rollout --scene env1 --actions /dev/zero"), "larger than the limit");
}

TEST(HostileInputTest, AnArgumentThatIsNotUtf8IsRefusedBeforeAnythingIsWritten) {
  TempDir dir;
  const std::string out = dir.file("out\xff");
  expect_one_line_error(run_cli("plan --planner nlopt-slsqp --scene env1 --out '" + out + "'"), "not valid UTF-8");
  EXPECT_FALSE(fs::exists(out));
}

TEST(HostileInputTest, ASymlinkLoopAsOutputIsTheUsersError) {
  TempDir dir;
  fs::create_symlink(dir.file("b"), dir.file("a"));
  fs::create_symlink(dir.file("a"), dir.file("b"));
  expect_one_line_error(run_cli("plan --planner nlopt-slsqp --scene env1 --out " + dir.file("a") + "/x"),
                        "Too many levels of symbolic links");
}

TEST(HostileInputTest, RolloutCreatesTheDirectoryOfItsOutput) {
  TempDir dir;
  const CliRun r = run_cli("rollout --scene env1 --out " + dir.file("a/b/trajectory.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("a/b/trajectory.csv")));
}

TEST(HostileInputTest, RolloutFliesAPlannersOwnPathFile) {
  TempDir dir;
  const CliRun plan = run_cli("plan --planner nlopt-slsqp --scene env2 --time-limit 5 --out " + dir.file("plan"));
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const auto planned = nlohmann::json::parse(plan.out);
  const CliRun r = run_cli("rollout --scene env2 --actions " + dir.file("plan/path.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flown = nlohmann::json::parse(r.out);
  EXPECT_EQ(flown["return"], planned["return"]);  // the same torques, the same replay
  EXPECT_EQ(flown["clean"], true);
  EXPECT_FALSE(flown.contains("torques_unused"));  // a path's last tau is no transition
}

TEST(HostileInputTest, RolloutTellsALandingThroughObstaclesFromACleanOne) {
  // Zero torque in env2 flies the diagonal through the obstacle at (10, 10) and (5, 5).
  const CliRun r = run_cli("rollout --scene env2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["landed"], true);
  EXPECT_EQ(summary["clean"], false);
  EXPECT_GT(summary["collision_steps"].get<int>(), 0);
  EXPECT_FALSE(summary.contains("success"));
}

TEST(HostileInputTest, APathWhoseClockDoesNotMatchTheSceneIsRefused) {
  TempDir dir;
  ASSERT_EQ(run_cli("plan --planner nlopt-slsqp --scene env1 --time-limit 2 --out " + dir.file("plan")).exit_code, 0);
  const std::string text = read_file(dir.file("plan/path.csv"));
  // Halve every time stamp: the same states, claimed at 0.05 s per step.
  std::ifstream in(dir.file("plan/path.csv"));
  std::string line, halved;
  std::getline(in, line);
  halved = line + "\n";
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    halved += format_double(std::stod(line.substr(0, comma)) / 2.0) + line.substr(comma) + "\n";
  }
  const std::string file = dir.write("halved.csv", halved);
  expect_one_line_error(run_cli("eval --scene env1 --path " + file + " --out " + dir.file("eval")),
                        "column 't' steps by 0.05 s, the scene's dt is 0.1 s");
  EXPECT_FALSE(fs::exists(dir.file("eval/summary.json")));

  // Time that goes backwards is refused by the reader, on its line.
  std::string backwards = text;
  backwards.replace(backwards.find("\n0.1,"), 5, "\n-1,");
  expect_one_line_error(
      run_cli("eval --scene env1 --path " + dir.write("backwards.csv", backwards) + " --out " + dir.file("eval")),
      "backwards.csv:3: column 't': -1 does not increase");
}

TEST(HostileInputTest, EvalOfAPolicyFliesTheSceneItWasTrainedOn) {
  TempDir dir;
  const CliRun train = run_cli("train --agent sac --scene env2 --episodes 1 --seed 1 --set hidden_units=8 --out " +
                               dir.file("run"));
  ASSERT_EQ(train.exit_code, 0) << train.err;
  const CliRun r = run_cli("eval --policy " + dir.file("run") + " --out " + dir.file("eval"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["scene"], "env2");
  expect_one_line_error(run_cli("eval --path " + dir.file("run/path.csv") + " --out " + dir.file("eval2")),
                        "--scene: required with --path");
}

// A full disk, as a file size limit makes it: every write past 4 KiB fails.
TEST(HostileInputTest, AFullDiskLeavesNoPathWithoutItsRunRecord) {
  TempDir dir;
  const char* cli = std::getenv("UAVBENCH_CLI");
  const std::string program = cli ? cli : UAVBENCH_BINARY_DIR "/uavbench";
  const std::string command = "trap '' XFSZ; ulimit -f 4; " + program +
                              " plan --planner nlopt-slsqp --scene env2 --time-limit 2 --out " + dir.file("plan") + " > " +
                              dir.file("out") + " 2> " + dir.file("err");
  const int status = std::system(("bash -c \"" + command + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << read_file(dir.file("err"));
  EXPECT_NE(read_file(dir.file("err")).find("File too large (none of the files written with it was changed)"),
            std::string::npos) << read_file(dir.file("err"));
  EXPECT_EQ(testing::line_count(read_file(dir.file("err"))), 1);
  // Neither the path nor the record that scores it; no temporary left.
  EXPECT_FALSE(fs::exists(dir.file("plan/path.csv")));
  EXPECT_FALSE(fs::exists(dir.file("plan/run.json")));
  EXPECT_TRUE(fs::is_empty(dir.file("plan")));
}

TEST(HostileInputTest, AHugePathIsRefusedBeforeItIsParsed) {
  TempDir dir;
  const std::string file = dir.file("huge.csv");
  fs::resize_file(dir.write("huge.csv", "t,x,y,z,psi,psi_dot,tau\n"), std::uintmax_t{40} << 20);  // sparse
  expect_one_line_error(run_cli("eval --scene env2 --path " + file + " --out " + dir.file("eval")),
                        "huge.csv: larger than the limit of 32 MiB");
}

TEST(HostileInputTest, AnOutputDirectoryWithAQuoteStillGetsItsFigure) {
  TempDir dir;
  ASSERT_EQ(run_cli("plan --planner nlopt-slsqp --scene env1 --time-limit 1 --out " + dir.file("plan")).exit_code, 0);
  const std::string out = dir.file("it's here");
  const CliRun r = run_cli("eval --scene env1 --path " + dir.file("plan/path.csv") + " --figure --out \"" + out + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(fs::path(out) / "tracking_fig7.png"));
}

// stderr is for what a user must read: a plan that ran prints its result on
// stdout and nothing else, unless asked for more.
TEST(HostileInputTest, PlanIsQuietOnStderrUnlessVerbose) {
  TempDir dir;
  const CliRun quiet = run_cli("plan --planner ompl-rrt --scene env2 --time-limit 0.5 --out " + dir.file("a"));
  EXPECT_TRUE(quiet.exit_code == 0 || quiet.exit_code == 4) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  const CliRun verbose = run_cli("plan --planner ompl-rrt --scene env2 --time-limit 0.5 --verbose --out " + dir.file("b"));
  EXPECT_NE(verbose.err.find("uavbench plan: planner ompl-rrt"), std::string::npos) << verbose.err;
}

TEST(HostileInputTest, TwoTrainersInOneDirectoryAreRefused) {
  TempDir dir;
  const std::string run = dir.file("run");
  const int pid = testing::start_cli_in_own_group(
      "train --agent sac --scene env1 --episodes 100000 --seed 1 --set hidden_units=8 --set checkpoint_every=1 --out " + run,
      dir.file("log"));
  ASSERT_GT(pid, 0);
  for (int i = 0; i < 600 && !fs::exists(run + "/training_state.bin"); ++i) usleep(50000);
  const CliRun second = run_cli("train --resume " + run);
  kill(-pid, SIGKILL);
  expect_one_line_error(second, run + ": another training run is running into this directory (pid " + std::to_string(pid) + ")");
}

}  // namespace
}  // namespace uavbench
