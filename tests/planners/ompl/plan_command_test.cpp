// `uavbench plan`, `planners` and `plan-bench` as a user runs them.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "planner_test_util.hpp"
#include "support/cli_run.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::run_cli;

std::string read(const fs::path& file) { return read_file(file.string()); }

class PlanCommandTest : public ::testing::Test {
 protected:
  testing::TempDir tmp_;
  fs::path dir_ = tmp_.path() / "out";  // made by the command under test
};

// RRT stops at its first exact solution, so the limit only has to be out of
// reach: 20 s ran out once under the sanitizers on two loaded cores.
TEST_F(PlanCommandTest, PlanWritesPathAndRunJsonAndExitsZeroWhenItLands) {
  const CliRun run = run_cli("plan --planner ompl-rrt --scene env2 --time-limit 300 --seed 0 --set goal_bias=0.1 --out " +
                          dir_.string());
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("\"status\":\"exact\""), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"clean\":true"), std::string::npos) << run.out;
  EXPECT_EQ(read(dir_ / "path.csv").rfind("t,x,y,z,psi,psi_dot,tau\n", 0), 0u);
  const std::string json = read(dir_ / "run.json");
  for (const char* key : {"\"settings\"", "\"goal_bias\": \"0.1\"", "\"planning_time_s\"", "\"tree_size\"",
                          "\"max_state_difference\": 0.0", "\"seed\": 0"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  }
}

TEST_F(PlanCommandTest, WalledInGoalExitsWithTheNoSolutionCode) {
  const CliRun run =
      run_cli("plan --planner ompl-sst --scene " + testing::walled_goal_scene() + " --time-limit 0.5 --out " + dir_.string());
  EXPECT_EQ(run.exit_code, 4) << run.out;
  EXPECT_NE(run.out.find("no solution"), std::string::npos) << run.out;
  EXPECT_NE(read(dir_ / "run.json").find("\"status\": \"approximate\""), std::string::npos);
}

TEST_F(PlanCommandTest, BadInputIsRefusedWithExitCodeTwo) {
  EXPECT_EQ(run_cli("plan --planner no-such --scene env2 --out " + dir_.string()).exit_code, 2);
  EXPECT_EQ(run_cli("plan --planner ompl-sst --scene env2 --set goal_bias=7 --out " + dir_.string()).exit_code, 2);
  EXPECT_EQ(run_cli("plan --planner ompl-sst --scene env2 --time-limit -1 --out " + dir_.string()).exit_code, 2);
  EXPECT_EQ(run_cli("plan --planner ompl-sst --scene env2 --seed -1 --out " + dir_.string()).exit_code, 2);
  EXPECT_EQ(run_cli("plan --planner ompl-sst --scene env2 --seed 1e3 --out " + dir_.string()).exit_code, 2);
  // A budget this long would overflow the planners' clock deadline.
  EXPECT_EQ(run_cli("plan --planner ompl-sst --scene env2 --time-limit 1e10 --out " + dir_.string()).exit_code, 2);
  EXPECT_EQ(run_cli("plan --planner ompl-sst --scene env2 --time-limit inf --out " + dir_.string()).exit_code, 2);
  // --out where a file is, or empty: one error line, exit 2 (not an internal error).
  write_file_atomically((tmp_.path() / "file").string(), "x");
  for (const std::string& out : {(tmp_.path() / "file").string(), std::string("''")}) {
    const CliRun run = run_cli("plan --planner ompl-sst --scene env2 --time-limit 0.1 --out " + out);
    EXPECT_EQ(run.exit_code, 2) << out;
    EXPECT_EQ(run.err.rfind("uavbench: error: --out", 0), 0u) << run.err;
  }
}

TEST_F(PlanCommandTest, PlanBenchRefusesAnUnwritableLogBeforeAnyRun) {
  for (const std::string& out : {std::string("/nonexistent/x.log"), tmp_.path().string()}) {
    const CliRun run = run_cli("plan-bench --scene env2 --planners ompl-est --runs 1 --time-limit 20 --out " + out);
    EXPECT_EQ(run.exit_code, 2) << out;
    // The single line is the error: no run was started.
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_EQ(run.err.rfind("uavbench: error: --out", 0), 0u) << run.err;
  }
}

TEST_F(PlanCommandTest, PlannersListsEveryOmplPlanner) {
  const CliRun run = run_cli("planners --settings");
  EXPECT_EQ(run.exit_code, 0);
  for (const std::string& name : testing::ompl_planner_names()) EXPECT_NE(run.out.find(name + "  "), std::string::npos) << name;
  EXPECT_NE(run.out.find("selection_radius"), std::string::npos);
}

TEST_F(PlanCommandTest, PlanBenchWritesAnOmplLogAndCsv) {
  fs::create_directories(dir_);
  const fs::path log = dir_ / "bench.log";
  const fs::path csv = dir_ / "bench.csv";
  const CliRun run = run_cli("plan-bench --scene env2 --planners ompl-est,ompl-kpiece1 --runs 2 --time-limit 20 --out " +
                          log.string() + " --csv " + csv.string());
  EXPECT_EQ(run.exit_code, 0);
  const std::string text = read(log);
  EXPECT_EQ(text.rfind("OMPL version", 0), 0u);
  EXPECT_NE(text.find("\n2 planners\nompl-est\n"), std::string::npos);
  EXPECT_NE(text.find("\nreturn REAL\n"), std::string::npos);
  EXPECT_NE(read(csv).find("ompl-kpiece1,1,"), std::string::npos);
}

}  // namespace
}  // namespace uavbench
