// A refused command leaves nothing (issue 44): every command, given input
// it refuses, exits 2 with one error line and makes neither its output
// directory nor its output file. Each case once left an empty directory
// behind, or read a file's first YAML document and dropped the rest.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::expect_one_line_error;
using testing::run_cli;
using testing::TempDir;

struct RefusedCase {
  std::string name;
  std::string arguments;  // OUT stands for the output that must not appear
  std::string error;      // part of the one error line
};

std::string with_out(std::string arguments, const std::string& out) {
  for (std::size_t at = arguments.find("OUT"); at != std::string::npos; at = arguments.find("OUT", at + out.size())) {
    arguments.replace(at, 3, out);
  }
  return arguments;
}

class RefusedCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    two_scenes_ = files_.write("two-scenes.yaml", "name: first\n---\nname: second\n");
    two_settings_ = files_.write("two-settings.yaml", "learning_rate: 0.001\n---\nbatch_size: 64\n");
    two_vehicles_ = files_.write("two-vehicles.yaml", "hexarotor: {mass: 2.0}\n---\nhexarotor: {mass: 3.0}\n");
    two_suites_ = files_.write("two-suites.yaml", "name: first\nscenes: [env1]\nseeds: [1]\n---\nname: second\n");
    const testing::CliRun path = run_cli("rollout --scene env1 --out " + files_.file("path.csv"));
    ASSERT_EQ(path.exit_code, 0) << path.err;
    const testing::CliRun queries = run_cli("queries --scene env2-random --count 2 --seed 1 --out " + files_.file("q.csv"));
    ASSERT_EQ(queries.exit_code, 0) << queries.err;
  }

  TempDir files_;
  std::string two_scenes_, two_settings_, two_vehicles_, two_suites_;
};

TEST_F(RefusedCommandTest, NoRefusedCommandLeavesItsOutputBehind) {
  const std::string path = files_.file("path.csv"), queries = files_.file("q.csv");
  const std::vector<RefusedCase> cases = {
      // The planner reads its warm start only when it plans.
      {"plan, a warm start that is not there",
       "plan --planner nlopt-slsqp --scene env2 --time-limit 1 --seed 1 --set warm_start=/nonexistent.csv --out OUT",
       "/nonexistent.csv: cannot read"},
      {"plan, a warm start that is a directory",
       "plan --planner nlopt-slsqp --scene env2 --time-limit 1 --seed 1 --set warm_start=/tmp --out OUT",
       "/tmp: is a directory"},
      {"plan, a scene of two documents", "plan --planner zero-torque --scene " + two_scenes_ + " --out OUT",
       two_scenes_ + ":2: a second YAML document"},
      {"rollout, an output that names a directory", "rollout --scene env1 --out OUT/sub/", "is a directory"},
      {"rollout, a scene of two documents", "rollout --scene " + two_scenes_ + " --out OUT/t.csv",
       ":2: a second YAML document"},
      {"train, settings of two documents",
       "train --agent sac --scene env1 --episodes 1 --seed 0 --quiet --config " + two_settings_ + " --out OUT",
       two_settings_ + ":2: a second YAML document"},
      {"train, a demonstration that is not there",
       "train --agent sac --scene env1 --episodes 1 --seed 0 --quiet --demonstrations /nonexistent.csv --out OUT",
       "/nonexistent.csv"},
      {"eval, a vehicle of two documents", "eval --path " + path + " --scene env1 --vehicle " + two_vehicles_ + " --out OUT",
       two_vehicles_ + ":2: a second YAML document"},
      {"eval, queries for a policy that is not there",
       "eval --policy /nonexistent --queries " + queries + " --scene env2-random --out OUT", "no policy.bin"},
      {"suite, a suite of two documents", "suite " + two_suites_ + " --out OUT", two_suites_ + ":4: a second YAML document"},
      {"report, of a directory that is no suite", "report " + files_.file("none") + " --out OUT", "not a suite directory"},
      {"queries, a scene of two documents", "queries --scene " + two_scenes_ + " --count 2 --out OUT",
       ":2: a second YAML document"},
      {"plan-bench, a scene of two documents", "plan-bench --scene " + two_scenes_ + " --planners zero-torque --out OUT",
       ":2: a second YAML document"},
  };
  for (const RefusedCase& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    const std::string out = dir.file("out");
    expect_one_line_error(run_cli(with_out(c.arguments, out)), c.error);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(RefusedCommandTest, PlanForQueriesWithAMissingWarmStartLeavesNothing) {
  // It says what it starts on before the first query plans, then refuses.
  TempDir dir;
  const testing::CliRun r = run_cli("plan --planner nlopt-slsqp --scene env2-random --queries " + files_.file("q.csv") +
                           " --time-limit 0.2 --set warm_start=/nonexistent.csv --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("uavbench: error: /nonexistent.csv: cannot read"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST_F(RefusedCommandTest, SceneShowRefusesASecondDocument) {
  expect_one_line_error(run_cli("scene show " + two_scenes_), two_scenes_ + ":2: a second YAML document");
}

TEST_F(RefusedCommandTest, AnOutputDirectoryThatExistedIsKept) {
  // Only what the command would have made is left unmade: a directory the
  // user gave that was there before stays, with what it held.
  TempDir dir;
  const std::string kept = dir.write("kept.txt", "mine");
  expect_one_line_error(
      run_cli("plan --planner nlopt-slsqp --scene env2 --time-limit 1 --set warm_start=/nonexistent.csv --out " +
              dir.path().string()),
      "/nonexistent.csv: cannot read");
  EXPECT_TRUE(fs::exists(kept));
}

TEST_F(RefusedCommandTest, AGoodPlanStillMakesItsDirectoryAndParents) {
  TempDir dir;
  const testing::CliRun r = run_cli("plan --planner zero-torque --scene env1 --out " + dir.file("a/b"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("a/b/path.csv")));
  EXPECT_TRUE(fs::exists(dir.file("a/b/run.json")));
}

}  // namespace
}  // namespace uavbench
