// The Slurm backend against a real Slurm (issue 16): each test starts a
// single-node Slurm of its own with scripts/slurm-local.sh (munge,
// slurmctld and slurmd on this machine, on ports of its own) and stops it at
// the end. Needs root, as CI has; nothing here is mocked.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/mujoco.hpp"
#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/subprocess.hpp"
#include "uavbench/eval/suite/slurm_backend.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::CliRun;
using testing::group_ends;
using testing::group_running;
using testing::run_cli;
using testing::TempDir;

constexpr const char* kSlurmLocal = UAVBENCH_SOURCE_DIR "/scripts/slurm-local.sh";
constexpr const char* kSmokeSuite = UAVBENCH_SOURCE_DIR "/suites/smoke.yaml";

// A Slurm of this test's own, for as long as the test runs.
class LocalSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(geteuid(), 0u) << "the Slurm tests start slurmd and need root (CI runs as root)";
    dir_ = std::make_unique<TempDir>();
    slurm_dir_ = dir_->file("slurm");
    // Each test is a process of its own (ctest runs them at once): a port pair per process.
    const std::string port = std::to_string(20000 + 2 * (getpid() % 10000));
    setenv("SLURM_LOCAL_PORT", port.c_str(), 1);
    setenv("SLURM_LOCAL_OWNER", std::to_string(getpid()).c_str(), 1);
    const CommandOutput started = run_command({"bash", kSlurmLocal, "start", slurm_dir_});
    ASSERT_EQ(started.exit_code, 0) << started.err;
    setenv("SLURM_CONF", (slurm_dir_ + "/slurm.conf").c_str(), 1);
  }
  void TearDown() override {
    if (dir_) run_command({"bash", kSlurmLocal, "stop", slurm_dir_});
    unsetenv("SLURM_CONF");
  }

  std::unique_ptr<TempDir> dir_;
  std::string slurm_dir_;
};

bool wait_for(const std::function<bool()>& done, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return done();
}

bool job_in_queue(const std::string& job) {
  const CommandOutput queue = run_command({"squeue", "-h", "-r", "-j", job, "-o", "%K"});
  return queue.exit_code == 0 && !queue.out.empty();
}

int finished_cells(const fs::path& out) {
  int n = 0;
  for (const SuiteCell& cell : suite_cells(load_suite(kSmokeSuite))) n += fs::exists(out / cell.dir / "cell.json");
  return n;
}

// The report's tables without what depends on the machine's speed: every
// timing column, and what planners found, since each stops at a wall-clock
// limit (under load even NLopt's SLSQP gets through fewer starts in the
// smoke suite's 2 s). Learners are deterministic: their rows stay whole.
std::map<std::string, std::string> deterministic_tables(const fs::path& out) {
  static const std::set<std::string> kTimings = {
      "wall_s", "compute_time_s_mean", "compute_time_s_std", "learning_time_min_mean", "learning_time_min_std",
      "steps_per_s_mean", "planning_time_s_median", "first_solution_s_median"};
  static const std::set<std::string> kPlannerKeys = {"scene", "method", "planner", "seed", "kind", "cells", "paths"};
  std::set<std::string> learners;
  for (const SuiteMethod& method : load_suite(kSmokeSuite).methods) {
    if (method.kind == SuiteMethod::Kind::kLearner) learners.insert(method.label);
  }
  std::map<std::string, std::string> tables;
  for (const char* name : {"cells", "comparison", "curves", "learning", "planners"}) {
    const CsvTable table = CsvTable::read((out / "tables" / (std::string(name) + ".csv")).string());
    std::ostringstream text;
    for (std::size_t row = 0; row < table.rows(); ++row) {
      const std::string method = table.has_column("method") ? table.text(row, "method") : table.text(row, "planner");
      for (const std::string& column : table.columns()) {
        if (kTimings.count(column) || (!learners.count(method) && !kPlannerKeys.count(column))) continue;
        text << column << "=" << table.text(row, column) << " ";
      }
      text << "\n";
    }
    tables[name] = text.str();
  }
  return tables;
}

TEST_F(LocalSlurm, TheSmokeSuiteOnSlurmScancelledInPartAndResumedReportsWhatTheLocalBackendReports) {
  const std::string local = dir_->file("local"), cluster = dir_->file("cluster");
  const CliRun reference = run_cli(std::string("suite ") + kSmokeSuite + " --out " + local + " --jobs 2 --quiet");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;

  // Detached, two tasks at a time; a part of the array cancelled once a few cells are done.
  const CliRun submitted = run_cli(std::string("suite ") + kSmokeSuite + " --out " + cluster +
                                   " --backend slurm --array-max 2 --detach");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  ASSERT_EQ(submitted.out.rfind("slurm job: ", 0), 0u) << submitted.out;
  const std::string job = submitted.out.substr(11, submitted.out.find('\n') - 11);
  ASSERT_TRUE(wait_for([&] { return finished_cells(cluster) >= 4; }, 300)) << "no cell finished on Slurm";
  ASSERT_EQ(run_command({"scancel", job + "_[8-19]"}).exit_code, 0);
  ASSERT_TRUE(wait_for([&] { return !job_in_queue(job); }, 120));
  const int done_before = finished_cells(cluster);
  ASSERT_LT(done_before, 20) << "the whole array finished before it was cancelled";

  // A resume submits exactly the cells without a result, and waits for them.
  const CliRun resumed = run_cli(std::string("suite ") + kSmokeSuite + " --out " + cluster +
                                 " --backend slurm --resume --poll-every 0.5");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const json jobs = json::parse(read_file(cluster + "/slurm/jobs.json"));
  ASSERT_EQ(jobs["submissions"].size(), 2u);
  EXPECT_EQ(jobs["submissions"][1]["cells"].size(), static_cast<std::size_t>(20 - done_before));
  EXPECT_EQ(finished_cells(cluster), 20);

  EXPECT_EQ(deterministic_tables(cluster), deterministic_tables(local));
  // Every cell says where it ran.
  const std::string second_job = jobs["submissions"][1]["job_id"];
  for (const SuiteCell& cell : suite_cells(load_suite(kSmokeSuite))) {
    const json record = json::parse(read_file(cluster + "/" + cell.dir + "/cell.json"));
    EXPECT_EQ(record["ran_on"]["backend"], "slurm") << cell.dir;
    const std::string ran_in = record["ran_on"].value("slurm_job_id", "");
    EXPECT_TRUE(ran_in == job || ran_in == second_job) << cell.dir << ": " << ran_in;
    EXPECT_TRUE(record["ran_on"].contains("slurm_task_id")) << cell.dir;
    EXPECT_FALSE(record["ran_on"].value("host", "").empty()) << cell.dir;
    const json local_record = json::parse(read_file(local + "/" + cell.dir + "/cell.json"));
    EXPECT_EQ(local_record["ran_on"]["backend"], "local");
  }
}

const char* const kLongTraining = R"(name: long
scenes: [env1]
seeds: [1]
learners:
  - {agent: sacher, episodes: 1000000, set: {hidden_units: 16, batch_size: 32, checkpoint_every: 5}}
)";

TEST_F(LocalSlurm, ACellOverItsTimeLimitIsReportedWithSlurmsReasonAndResumesFromItsCheckpoint) {
  const std::string suite = dir_->write("long.yaml", kLongTraining);
  const std::string out = dir_->file("out");
  const std::string cell = out + "/cells/sacher/env1/seed-1";
  const CliRun first = run_cli("suite " + suite + " --out " + out + " --backend slurm --time 1 --poll-every 0.5");
  EXPECT_EQ(first.exit_code, 1) << first.err;
  EXPECT_NE(first.err.find("TIMEOUT"), std::string::npos) << first.err;
  const json failed = json::parse(read_file(cell + "/failed.json"));
  EXPECT_NE(failed.value("reason", "").find("TIMEOUT (reason TimeLimit"), std::string::npos) << failed.dump();
  EXPECT_NE(failed.value("reason", "").find("--resume continues its checkpoint"), std::string::npos) << failed.dump();
  const CsvTable curve_then = CsvTable::read(cell + "/train/curve.csv");
  const std::size_t episodes_then = curve_then.rows();
  ASSERT_GT(episodes_then, 5u);
  // The report lists it as failed, with the reason.
  ASSERT_EQ(run_cli("report " + out).exit_code, 0);
  EXPECT_NE(read_file(out + "/report.md").find("TIMEOUT"), std::string::npos);

  const CliRun second = run_cli("suite " + suite + " --out " + out + " --backend slurm --time 1 --resume --poll-every 0.5");
  EXPECT_EQ(second.exit_code, 1) << second.err;
  const CsvTable curve = CsvTable::read(cell + "/train/curve.csv");
  EXPECT_GT(curve.rows(), episodes_then) << "the second task did not get further";
  for (std::size_t row = 0; row < curve.rows(); ++row) {
    ASSERT_EQ(curve.text(row, "episode"), std::to_string(row + 1)) << "episodes lost or repeated at row " << row;
  }
  // The first checkpoint's episodes are the first task's, wall times included:
  // the second task continued them instead of starting over.
  for (std::size_t row = 0; row < 5; ++row) EXPECT_EQ(curve.text(row, "wall_s"), curve_then.text(row, "wall_s"));
}

TEST_F(LocalSlurm, BadSlurmOptionsAreOneLineErrorsBeforeAnythingIsSubmitted) {
  const std::string out = dir_->file("out");
  const CliRun bad_time = run_cli(std::string("suite ") + kSmokeSuite + " --out " + out + " --backend slurm --time soon");
  EXPECT_EQ(bad_time.exit_code, 2);
  EXPECT_NE(bad_time.err.find("--time: 'soon' is not a Slurm time"), std::string::npos) << bad_time.err;
  const CliRun without_backend = run_cli(std::string("suite ") + kSmokeSuite + " --out " + out + " --partition p");
  EXPECT_EQ(without_backend.exit_code, 2);
  EXPECT_NE(without_backend.err.find("only with --backend slurm"), std::string::npos) << without_backend.err;
  const CliRun no_partition = run_cli(std::string("suite ") + kSmokeSuite + " --out " + out +
                                      " --backend slurm --partition no-such-partition");
  EXPECT_EQ(no_partition.exit_code, 2);
  EXPECT_NE(no_partition.err.find("sbatch exited"), std::string::npos) << no_partition.err;
  EXPECT_EQ(std::count(no_partition.err.begin(), no_partition.err.end(), '\n'), 2) << no_partition.err;  // announce + error
}

// A MuJoCo learner's cell (docs/suites.md, "MuJoCo tasks") is an array
// task like any other, beside a planner's on a UAV scene, with a time limit
// from its steps.
TEST_F(LocalSlurm, AMujocoCellRunsAsAnArrayTaskBesideAUavCell) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  const std::string suite = dir_->write("mixed.yaml", R"(name: mixed
scenes: [env1, mujoco:hopper]
seeds: [1]
learners:
  - {agent: sac, steps: 600, scenes: [mujoco:hopper],
     set: {hidden_units: 16, batch_size: 16, warmup_steps: 100, eval_every_steps: 200, eval_episodes: 2}}
planners:
  - {planner: nlopt-slsqp, time_limit: 1}
)");
  const std::string out = dir_->file("out");
  const CliRun r = run_cli("suite " + suite + " --out " + out + " --backend slurm --poll-every 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json jobs = json::parse(read_file(out + "/slurm/jobs.json"));
  ASSERT_EQ(jobs["submissions"].size(), 1u);
  EXPECT_EQ(jobs["submissions"][0]["cells"].size(), 2u);  // no planner cell on the task
  const std::vector<std::string> sbatch = jobs["submissions"][0]["sbatch"];
  // Either cell within a minute (600 steps at 20 ms, the planner at 3 x 1 s), plus ten minutes.
  EXPECT_NE(std::find(sbatch.begin(), sbatch.end(), "--time=11"), sbatch.end());
  const json record = json::parse(read_file(out + "/cells/sac/mujoco-hopper/seed-1/cell.json"));
  EXPECT_EQ(record["ran_on"]["backend"], "slurm");
  EXPECT_EQ(record["steps"].size(), 1u);
  EXPECT_NE(read_file(out + "/report.md").find("## MuJoCo locomotion"), std::string::npos);
  EXPECT_EQ(CsvTable::read(out + "/tables/locomotion.csv").rows(), 1u);
}

// A job still running when this Slurm stops ends with it: its slurmstepd is
// a daemon of its own, which slurmd's end would leave running, and with it a
// suite cell taking a core after its test has gone.
TEST_F(LocalSlurm, StoppingItEndsTheJobsStillRunning) {
  const std::string pid_file = dir_->file("job.pid");
  const CommandOutput submitted = run_command(
      {"sbatch", "--parsable", "-o", dir_->file("job.out"), "--wrap", "echo $$ > " + shell_quoted(pid_file) + "; sleep 600"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  ASSERT_TRUE(wait_for([&] { return fs::exists(pid_file) && read_file(pid_file).find('\n') != std::string::npos; }, 60.0))
      << "the job did not start";
  const int job_group = std::stoi(read_file(pid_file));  // the job's shell leads its process group
  ASSERT_TRUE(group_running(job_group));
  const CommandOutput stopped = run_command({"bash", kSlurmLocal, "stop", slurm_dir_});
  EXPECT_EQ(stopped.exit_code, 0) << stopped.err;
  EXPECT_TRUE(group_ends(job_group, 5.0)) << "the job's processes outlived the Slurm that ran them";
}

TEST(SlurmBatchScriptTest, TaskIRunsCellIThroughSuiteCellWithQuotedPaths) {
  const SuiteSpec spec = load_suite(kSmokeSuite);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  const std::vector<const SuiteCell*> two = {&cells[0], &cells[5]};
  const std::string script = slurm_batch_script("/opt/uav bench/uavbench", "/s/smoke.yaml", "/o/it's", two);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(script.find("  '" + cells[0].dir + "'\n  '" + cells[5].dir + "'\n)"), std::string::npos) << script;
  EXPECT_NE(script.find("exec '/opt/uav bench/uavbench' suite-cell '/s/smoke.yaml' --out '/o/it'\\''s' --cell "
                        "\"${cells[$SLURM_ARRAY_TASK_ID]}\""),
            std::string::npos)
      << script;
}

TEST(SlurmBatchScriptTest, TheDefaultTimeLimitCoversTheLongestCellWithHeadroom) {
  const SuiteSpec spec = load_suite(kSmokeSuite);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  std::vector<const SuiteCell*> all;
  for (const SuiteCell& cell : cells) all.push_back(&cell);
  // 6 episodes of at most max_steps at 25 steps/s, or 3 x 2 s of NLopt, plus ten minutes.
  const int minutes = default_task_minutes(spec, all);
  EXPECT_GE(minutes, 11);
  EXPECT_LE(minutes, 12);
}

// A MuJoCo learner's budget is its steps at 20 ms each (docs/suites.md, "On
// a cluster"): 600,000 steps are 200 minutes, plus ten.
TEST(SlurmBatchScriptTest, AMujocoCellIsGivenTimeForItsSteps) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  TempDir dir;
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", R"(name: m
scenes: [env1, mujoco:walker2d]
seeds: [1]
learners:
  - {agent: td3, steps: 600000, scenes: [mujoco:walker2d]}
planners:
  - {planner: nlopt-slsqp, time_limit: 10}
)"));
  const std::vector<SuiteCell> cells = suite_cells(spec);
  ASSERT_EQ(cells.size(), 2u);
  std::vector<const SuiteCell*> all;
  for (const SuiteCell& cell : cells) all.push_back(&cell);
  EXPECT_EQ(default_task_minutes(spec, all), 200 + 10);
  EXPECT_EQ(default_task_minutes(spec, {&cells[0]}), 1 + 10);  // the planner alone: 3 x 10 s
}

}  // namespace
}  // namespace uavbench
