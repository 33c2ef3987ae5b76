// Runs suites/smoke.yaml end to end through the `uavbench` program and checks
// every output a user relies on: cells, report, tables, figures, resume.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

// One run of the smoke suite shared by the tests below: it takes a while.
class SmokeSuiteTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    out_ = dir_->file("smoke");
    first_run_ = new CliRun(run_cli(std::string("suite ") + kSmokeSuite + " --out " + out_ + " --jobs 2"));
  }
  static void TearDownTestSuite() {
    delete first_run_;
    delete dir_;
  }
  static constexpr const char* kSmokeSuite = UAVBENCH_SOURCE_DIR "/suites/smoke.yaml";
  static TempDir* dir_;
  static std::string out_;
  static CliRun* first_run_;
};

TempDir* SmokeSuiteTest::dir_ = nullptr;
std::string SmokeSuiteTest::out_;
CliRun* SmokeSuiteTest::first_run_ = nullptr;

// One test, because the suite takes a while and ctest runs every test in a
// process of its own: the checks are the functions below.
void expect_every_cell_finished_with_its_outputs(const std::string& out_, const CliRun& first_run);
void expect_report_with_every_table_and_figure(const std::string& out_);
void expect_resume_recomputes_nothing(const std::string& out_);
void expect_a_report_on_part_of_the_suite(const std::string& out_);

TEST_F(SmokeSuiteTest, RunsEndToEndWithEveryOutputAndResumes) {
  ASSERT_EQ(first_run_->exit_code, 0) << first_run_->err;
  expect_every_cell_finished_with_its_outputs(out_, *first_run_);
  expect_report_with_every_table_and_figure(out_);
  expect_resume_recomputes_nothing(out_);
  expect_a_report_on_part_of_the_suite(out_);
}

void expect_every_cell_finished_with_its_outputs(const std::string& out_, const CliRun& first_run) {
  const char* kSmokeSuite = UAVBENCH_SOURCE_DIR "/suites/smoke.yaml";
  const SuiteSpec spec = load_suite(kSmokeSuite);
  for (const SuiteCell& cell : suite_cells(spec)) {
    const fs::path dir = fs::path(out_) / cell.dir;
    ASSERT_TRUE(fs::exists(dir / "cell.json")) << cell.dir;
    const auto record = nlohmann::json::parse(read_file((dir / "cell.json").string()));
    EXPECT_EQ(record["status"], "finished") << cell.dir;
    EXPECT_TRUE(fs::exists(dir / "eval" / "summary.json")) << cell.dir;
    EXPECT_TRUE(fs::exists(dir / "eval" / "tracking.csv")) << cell.dir;
    if (cell.method->kind == SuiteMethod::Kind::kLearner) {
      for (const char* file : {"curve.csv", "evals.csv", "policy.bin", "best.bin", "path.csv", "run.json"}) {
        EXPECT_TRUE(fs::exists(dir / "train" / file)) << cell.dir << "/train/" << file;
      }
      EXPECT_EQ(CsvTable::read((dir / "train" / "curve.csv").string()).rows(),
                static_cast<std::size_t>(cell.method->episodes));
    } else {
      EXPECT_TRUE(fs::exists(dir / "plan" / "path.csv")) << cell.dir;
      EXPECT_TRUE(fs::exists(dir / "plan" / "run.json")) << cell.dir;
    }
  }
  EXPECT_NE(first_run.err.find("20/20 cells"), std::string::npos) << "no progress line: " << first_run.err;
}

void expect_report_with_every_table_and_figure(const std::string& out_) {
  const std::string report = read_file(out_ + "/report.md");
  for (const char* section : {"## Planners and learners side by side", "## Learning", "## Figures",
                              "## Tracking, cell by cell", "### env2b"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  const CsvTable comparison = CsvTable::read(out_ + "/tables/comparison.csv");
  EXPECT_EQ(comparison.rows(), 5u * 4u);  // methods x scenes
  EXPECT_EQ(CsvTable::read(out_ + "/tables/learning.csv").rows(), 3u * 4u);
  EXPECT_EQ(CsvTable::read(out_ + "/tables/cells.csv").rows(), 20u);
  EXPECT_EQ(CsvTable::read(out_ + "/tables/curves.csv").rows(), 3u * 4u * 6u);  // learners x scenes x episodes
  // NLopt's env1 path is the straight diagonal: the hexarotor flies it within the bar.
  EXPECT_NE(report.find("| env1 | nlopt-slsqp | 1 | yes | -28.768 |"), std::string::npos);
  const std::string env1_nlopt = report.substr(report.find("| env1 | nlopt-slsqp | 1 |"));
  EXPECT_EQ(env1_nlopt.substr(0, env1_nlopt.find('\n')).rfind("| tracked |"),
            env1_nlopt.find('\n') - std::string("| tracked |").size());
  for (const char* scene : {"env1", "env2", "env2a", "env2b"}) {
    for (const char* kind : {"learning_", "paths_", "learner_paths_", "tracking_"}) {
      for (const char* extension : {".png", ".svg"}) {
        const fs::path figure = fs::path(out_) / "figures" / (kind + std::string(scene) + extension);
        ASSERT_TRUE(fs::exists(figure)) << figure;
        EXPECT_GT(fs::file_size(figure), 2000u) << figure;
        EXPECT_NE(report.find("figures/" + std::string(kind) + scene + ".png"), std::string::npos);
      }
    }
  }
}

void expect_resume_recomputes_nothing(const std::string& out_) {
  const char* kSmokeSuite = UAVBENCH_SOURCE_DIR "/suites/smoke.yaml";
  const auto before = fs::last_write_time(fs::path(out_) / "cells/sac/env1/seed-1/cell.json");
  const CliRun resumed = run_cli(std::string("suite ") + kSmokeSuite + " --out " + out_ + " --resume --jobs 2");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("0 run now, 20 kept from before"), std::string::npos) << resumed.out;
  EXPECT_EQ(fs::last_write_time(fs::path(out_) / "cells/sac/env1/seed-1/cell.json"), before);

  const CliRun again = run_cli(std::string("suite ") + kSmokeSuite + " --out " + out_);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
}

TEST(SuiteRunTest, AFailedCellIsReportedAndTheOthersStillRun) {
  // The warm start's file is read when the cell plans (a suite file's
  // settings are checked up front, but not the files they name).
  TempDir dir;
  const std::string suite = dir.write("suite.yaml", R"(name: failing
scenes: [env1]
seeds: [1]
planners:
  - {planner: nlopt-slsqp, label: broken, time_limit: 1, set: {warm_start: no-such-path.csv}}
  - {planner: nlopt-slsqp, time_limit: 1}
)");
  const CliRun r = run_cli("suite " + suite + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("failed cell: cells/broken/env1/seed-1"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("out/cells/broken/env1/seed-1/failed.json")));
  EXPECT_FALSE(fs::exists(dir.file("out/cells/broken/env1/seed-1/cell.json")));
  EXPECT_TRUE(fs::exists(dir.file("out/cells/nlopt-slsqp/env1/seed-1/cell.json")));
  ASSERT_TRUE(fs::exists(dir.file("out/report.md")));
  // The report names the failed cell and why, instead of leaving it out silently.
  const std::string report = read_file(dir.file("out/report.md"));
  EXPECT_NE(report.find("## Failed cells"), std::string::npos) << report;
  EXPECT_NE(report.find("| cells/broken/env1/seed-1 | plan exited 2: "), std::string::npos) << report;
  EXPECT_EQ(report.rfind("# Suite report: failing\n", 0), 0u) << "titled by the suite, not by the directory 'out'";
  EXPECT_NE(report.find("no-such-path.csv"), std::string::npos) << report;
}

TEST(SuiteRunTest, ResumeRefusesACellMadeWithOtherSettings) {
  TempDir dir;
  const std::string suite = dir.write("suite.yaml", R"(name: edited
scenes: [env1]
seeds: [1]
planners:
  - {planner: nlopt-slsqp, time_limit: 1}
)");
  ASSERT_EQ(run_cli("suite " + suite + " --out " + dir.file("out") + " --no-report").exit_code, 0);
  const std::string cell = dir.file("out/cells/nlopt-slsqp/env1/seed-1/cell.json");
  const std::string record_before = read_file(cell);
  const std::string suite_before = read_file(dir.file("out/suite.yaml"));
  // The same suite resumes; an edited one does not keep the stale cell.
  EXPECT_EQ(run_cli("suite " + suite + " --out " + dir.file("out") + " --resume --no-report").exit_code, 0);
  dir.write("suite.yaml", read_file(suite).replace(read_file(suite).find("time_limit: 1"), 13, "time_limit: 2"));
  const CliRun edited = run_cli("suite " + suite + " --out " + dir.file("out") + " --resume --no-report");
  EXPECT_EQ(edited.exit_code, 2);
  EXPECT_NE(edited.err.find("cells/nlopt-slsqp/env1/seed-1: made with"), std::string::npos) << edited.err;
  EXPECT_NE(edited.err.find("\"time_limit_s\":2.0"), std::string::npos) << edited.err;
  EXPECT_EQ(read_file(cell), record_before);
  EXPECT_EQ(read_file(dir.file("out/suite.yaml")), suite_before);  // nothing written before the check
  // A cell.json edited by hand is not taken for a finished cell.
  dir.write("suite.yaml", suite_before);
  write_file_atomically(cell, "{\"kind\": \"planner\",");
  const CliRun broken = run_cli("suite " + suite + " --out " + dir.file("out") + " --resume --no-report");
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("seed-1/cell.json: not valid JSON"), std::string::npos) << broken.err;
}

TEST(SuiteRunTest, OnlyRunsTheCellsItNamesAndResumeRunsTheRest) {
  TempDir dir;
  const std::string suite = dir.write("suite.yaml", R"(name: part
scenes: [env1, env2]
seeds: [1, 2]
planners:
  - {planner: nlopt-slsqp, time_limit: 1}
)");
  const std::string out = dir.file("out");
  auto finished = [&](const std::string& cell) { return fs::exists(out + "/cells/" + cell + "/cell.json"); };

  const CliRun typo = run_cli("suite " + suite + " --out " + out + " --only 'nlopt-slsqp/env3/*'");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("--only 'nlopt-slsqp/env3/*': matches no cell of"), std::string::npos) << typo.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing written before the check, not even --out";

  const CliRun part = run_cli("suite " + suite + " --out " + out + " --only '*/env2/*,*/env1/seed-2'");
  ASSERT_EQ(part.exit_code, 0) << part.err;
  EXPECT_NE(part.err.find("--only selects 3 of them (3 still to run)"), std::string::npos) << part.err;
  EXPECT_NE(part.out.find("cells: 4 (3 run now, 0 kept from before, 0 failed, 1 left for later by --only)"),
            std::string::npos) << part.out;
  EXPECT_FALSE(finished("nlopt-slsqp/env1/seed-1"));
  EXPECT_TRUE(finished("nlopt-slsqp/env1/seed-2"));
  EXPECT_TRUE(finished("nlopt-slsqp/env2/seed-1"));
  EXPECT_TRUE(finished("nlopt-slsqp/env2/seed-2"));
  // In the patterns' order, then the suite's (which has env1 first).
  const std::size_t first = part.err.find("started cells/nlopt-slsqp/env2/seed-1");
  const std::size_t second = part.err.find("started cells/nlopt-slsqp/env2/seed-2");
  const std::size_t third = part.err.find("started cells/nlopt-slsqp/env1/seed-2");
  ASSERT_NE(third, std::string::npos) << part.err;
  EXPECT_LT(first, second) << part.err;
  EXPECT_LT(second, third) << part.err;
  // '*' stays within one part of the name.
  const CliRun across = run_cli("suite " + suite + " --out " + out + " --resume --only 'nlopt-slsqp*'");
  EXPECT_EQ(across.exit_code, 2);
  EXPECT_NE(across.err.find("matches no cell"), std::string::npos) << across.err;
  // suite.json says which cells a session was asked to run.
  const auto sessions = nlohmann::json::parse(read_file(out + "/suite.json"))["sessions"];
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0]["only"], nlohmann::json({"*/env2/*", "*/env1/seed-2"}));

  const CliRun rest = run_cli("suite " + suite + " --out " + out + " --resume --no-report");
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  EXPECT_NE(rest.out.find("cells: 4 (1 run now, 3 kept from before, 0 failed)"), std::string::npos) << rest.out;
  EXPECT_TRUE(finished("nlopt-slsqp/env1/seed-1"));
}

TEST(SuiteRunTest, ReportOfANonSuiteDirectoryIsAClearError) {
  TempDir dir;
  const CliRun r = run_cli("report " + dir.path().string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a suite directory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace uavbench

namespace uavbench {
namespace {

using testing::run_cli;
using testing::TempDir;

// One learning cell that trains until it is stopped, checkpointing only then.
const char* const kEndlessSuite = R"(name: endless
scenes: [env1]
seeds: [1]
learners:
  - {agent: sacher, episodes: 100000, set: {hidden_units: 16, checkpoint_every: 100000}}
)";

// Whether `file` appears within `seconds` (a cell's training has begun).
bool appears(const fs::path& file, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 10) && !fs::exists(file); ++i) usleep(100000);
  return fs::exists(file);
}

// Starts the endless suite into dir/out, logging to dir/log, in a process
// group of its own (so that a suite that does not stop is killed whole), and
// waits until its training has begun; the suite's pid, or -1.
int start_endless_suite(TempDir& dir, const std::string& progress_every) {
  const std::string suite = dir.write("suite.yaml", kEndlessSuite);
  const int pid = testing::start_cli_in_own_group(
      "suite " + suite + " --out " + dir.file("out") + " --no-report --progress-every " + progress_every, dir.file("log"));
  if (pid <= 0 || appears(dir.file("out/cells/sacher/env1/seed-1/train/curve.csv"), 60.0)) return pid;
  kill(-pid, SIGKILL);
  return -1;
}

// Whether the group of `pid` ends within two minutes; if not, it is killed.
bool stops(int pid) {
  if (testing::group_ends(pid, 120.0)) return true;
  kill(-pid, SIGKILL);
  return false;
}

// SIGTERM to the suite alone (what a session's end or `kill` sends) must
// reach the trainer through its worker, so that it checkpoints and stops.
TEST(SuiteRunTest, SigtermToTheSuiteCheckpointsTheRunningTrainer) {
  TempDir dir;
  const int pid = start_endless_suite(dir, "0.2");
  ASSERT_GT(pid, 0) << read_file(dir.file("log"));
  const fs::path train = dir.file("out/cells/sacher/env1/seed-1/train");
  EXPECT_FALSE(fs::exists(train / "training_state.bin"));
  // Between cell events the suite says how far the running trainer is.
  for (int i = 0; i < 100 && read_file(dir.file("log")).find(" episode ") == std::string::npos; ++i) usleep(100000);
  EXPECT_NE(read_file(dir.file("log")).find("running sacher/env1/seed-1 episode "), std::string::npos)
      << read_file(dir.file("log"));
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  ASSERT_TRUE(stops(pid)) << "the suite did not stop";
  EXPECT_TRUE(fs::exists(train / "training_state.bin"));
  EXPECT_FALSE(fs::exists(dir.file("out/cells/sacher/env1/seed-1/cell.json")));
  EXPECT_NE(read_file(dir.file("log")).find("interrupted cells/sacher/env1/seed-1"), std::string::npos)
      << read_file(dir.file("log"));
}

// Ctrl-C, `timeout` and Slurm signal every process of the group, and the
// worker passes the same stop on: the trainer gets it twice, and must still
// take it as one stop and checkpoint.
TEST(SuiteRunTest, SigtermToTheSuitesWholeGroupCheckpointsTheRunningTrainer) {
  TempDir dir;
  const int pid = start_endless_suite(dir, "0");
  ASSERT_GT(pid, 0) << read_file(dir.file("log"));
  const fs::path train = dir.file("out/cells/sacher/env1/seed-1/train");
  ASSERT_EQ(kill(-pid, SIGTERM), 0);
  ASSERT_TRUE(stops(pid)) << "the suite did not stop";
  EXPECT_TRUE(fs::exists(train / "training_state.bin")) << read_file(dir.file("out/cells/sacher/env1/seed-1/train.log"));
  EXPECT_NE(read_file(dir.file("log")).find("interrupted cells/sacher/env1/seed-1"), std::string::npos)
      << read_file(dir.file("log"));
}

// Two stops a moment apart are one stop (the second is the first passed on);
// only a stop 2 s or more after the first aborts without saving.
TEST(TrainStopTest, ASecondStopSoonAfterTheFirstStillCheckpoints) {
  TempDir dir;
  const int pid = testing::start_cli_in_own_group(
      "train --agent sacher --scene env1 --episodes 100000 --seed 1 --set hidden_units=16 --set checkpoint_every=100000 --out " +
          dir.file("run"),
      dir.file("log"));
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(appears(dir.file("run/curve.csv"), 60.0));
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  usleep(5000);
  kill(pid, SIGTERM);  // may find it gone already
  ASSERT_TRUE(stops(pid)) << "training did not stop";
  EXPECT_TRUE(fs::exists(dir.file("run/training_state.bin"))) << read_file(dir.file("log"));
  EXPECT_NE(read_file(dir.file("log")).find("after saving a checkpoint"), std::string::npos) << read_file(dir.file("log"));
}

TEST(SuiteRunTest, AnInterruptedTrainingCellContinuesFromItsCheckpoint) {
  TempDir dir;
  const std::string suite = dir.write("suite.yaml", R"(name: resumable
scenes: [env1]
seeds: [1]
learners:
  - {agent: sacher, episodes: 3, set: {checkpoint_every: 1}}
)");
  ASSERT_EQ(run_cli("suite " + suite + " --out " + dir.file("out") + " --no-report").exit_code, 0);
  // What a killed suite leaves: a checkpointed training run, no cell.json.
  const fs::path cell = dir.file("out/cells/sacher/env1/seed-1");
  fs::remove(cell / "cell.json");
  fs::remove_all(cell / "eval");
  const std::string curve_before = read_file((cell / "train" / "curve.csv").string());
  const CliRun resumed = run_cli("suite " + suite + " --out " + dir.file("out") + " --resume --no-report");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resumed cells/sacher/env1/seed-1"), std::string::npos) << resumed.err;
  const auto record = nlohmann::json::parse(read_file((cell / "cell.json").string()));
  EXPECT_EQ(record["resumed_training"], true);
  EXPECT_EQ(read_file((cell / "train" / "curve.csv").string()), curve_before);  // nothing trained twice
  EXPECT_TRUE(fs::exists(cell / "eval" / "summary.json"));
}

// A second suite on the same --out would delete the first one's cells; a
// suite killed with SIGKILL must not leave its workers and trainers running.
TEST(SuiteRunTest, OneSuitePerOutputAndNoneOutlivesAKill) {
  TempDir dir;
  const int pid = start_endless_suite(dir, "60");
  ASSERT_GT(pid, 0) << read_file(dir.file("log"));
  const fs::path train = dir.file("out/cells/sacher/env1/seed-1/train");

  const CliRun second = run_cli("suite " + dir.file("suite.yaml") + " --out " + dir.file("out") + " --resume --no-report");
  EXPECT_EQ(second.exit_code, 2);
  EXPECT_NE(second.err.find("another suite is running into this directory (pid " + std::to_string(pid) + ")"),
            std::string::npos) << second.err;

  ASSERT_EQ(kill(pid, SIGKILL), 0);
  // Its worker and the trainer are told by the kernel (SIGTERM) and stop,
  // the trainer with a checkpoint; the whole process group is gone.
  ASSERT_TRUE(stops(pid)) << "processes of the killed suite are still running";
  EXPECT_TRUE(fs::exists(train / "training_state.bin"));
  // The lock went with them: the same output can be taken again.
  const int fd = open(dir.file("out/.suite.lock").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  EXPECT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  close(fd);
}

TEST(SuiteRunTest, ResumeRefusesACellWhoseSceneFileChanged) {
  TempDir dir;
  dir.write("walls.yaml", "name: walls\nobstacles:\n  - {x: 10, y: 12, radius: 1}\n");
  const std::string suite = dir.write("suite.yaml", R"(name: edited-scene
scenes: [walls.yaml]
seeds: [1]
planners:
  - {planner: nlopt-slsqp, time_limit: 1}
)");
  ASSERT_EQ(run_cli("suite " + suite + " --out " + dir.file("out") + " --no-report").exit_code, 0);
  EXPECT_EQ(run_cli("suite " + suite + " --out " + dir.file("out") + " --resume --no-report").exit_code, 0);
  // The same file name, another scene: its cell no longer answers the suite.
  dir.write("walls.yaml", "name: walls\nobstacles:\n  - {x: 10, y: 13, radius: 1}\n");
  const CliRun edited = run_cli("suite " + suite + " --out " + dir.file("out") + " --resume --no-report");
  EXPECT_EQ(edited.exit_code, 2);
  EXPECT_NE(edited.err.find("cells/nlopt-slsqp/walls/seed-1: its scene, vehicle or demonstration file changed"),
            std::string::npos) << edited.err;
}

// How results/learning/ is made from the paper suite: a subset, elsewhere.
void expect_a_report_on_part_of_the_suite(const std::string& out_) {
  const std::string part = out_ + "-part";
  const CliRun r = run_cli("report " + out_ + " --out " + part + " --scenes env1,env2 --methods sac,sacher");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = read_file(part + "/report.md");
  EXPECT_NE(report.find("### env2\n"), std::string::npos);
  EXPECT_EQ(report.find("### env2b"), std::string::npos);
  EXPECT_EQ(report.find("| ddpg |"), std::string::npos);
  EXPECT_EQ(CsvTable::read(part + "/tables/learning.csv").rows(), 2u * 2u);
  EXPECT_EQ(CsvTable::read(part + "/tables/curves.csv").rows(), 2u * 2u * 6u);
  EXPECT_TRUE(fs::exists(part + "/figures/learning_env2.png"));
  EXPECT_FALSE(fs::exists(part + "/figures/learning_env2b.png"));

  const CliRun typo = run_cli("report " + out_ + " --out " + out_ + "-typo --methods sachr");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("'sachr'"), std::string::npos) << typo.err;
  EXPECT_FALSE(fs::exists(out_ + "-typo"));
}

}  // namespace
}  // namespace uavbench
