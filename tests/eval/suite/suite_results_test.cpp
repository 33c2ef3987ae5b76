#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "support/mujoco.hpp"
#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/report/suite_report.hpp"

namespace uavbench {
namespace {

// A learner trained with exploring_starts: its episodes from random starts
// are marked in curve.csv and do not count as the scene's successes.
TEST(SuiteResultsTest, TrainingSuccessesCountOnlyEpisodesFromTheScenesStart) {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("uavbench_results_test_" + std::to_string(::getpid()));
  const std::filesystem::path train = root / "cells" / "sacher" / "env2" / "seed-1" / "train";
  std::filesystem::create_directories(train);
  write_file_atomically((train.parent_path() / "cell.json").string(),
                        R"({"method": "sacher", "kind": "learner", "name": "sacher", "scene": "env2", "seed": 1})");
  write_file_atomically((train / "curve.csv").string(),
                        "episode,steps,return,success,collided,random_start,wall_s\n"
                        "1,200,-130,0,0,0,1\n2,40,-5,1,0,1,2\n3,150,-30,1,0,0,3\n4,30,-4,1,0,1,4\n");
  const std::vector<CellResult> results = read_suite_results(root.string());
  std::filesystem::remove_all(root);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].training_successes, 1);
  EXPECT_EQ(results[0].training_episodes, 4);
  EXPECT_EQ(results[0].scene_start_episodes, 2);
  EXPECT_EQ(results[0].training_clean_successes, 1);
}

// Each test builds a suite directory of one env2a cell in a TempDir.
class SuiteResultsFilesTest : public ::testing::Test {
 protected:
  // Writes `content` to cells/METHOD/env2a/seed-1/RELATIVE, making the
  // directories on the way; returns the file.
  std::filesystem::path write(const std::string& method, const std::string& relative, const std::string& content) {
    const std::filesystem::path file = dir_.path() / "cells" / method / "env2a" / "seed-1" / relative;
    std::filesystem::create_directories(file.parent_path());
    write_file_atomically(file.string(), content);
    return file;
  }
  std::vector<CellResult> results() const { return read_suite_results(dir_.path().string()); }
  testing::TempDir dir_;
};

// On env2a every landing flies through an obstacle's margin first: those
// are successes as the paper counts them, but not clean ones.
TEST_F(SuiteResultsFilesTest, LandingsAfterACollisionAreCountedApart) {
  write("sac", "cell.json", R"({"method": "sac", "kind": "learner", "scene": "env2a", "seed": 1})");
  write("sac", "train/curve.csv",
        "episode,steps,return,success,collided,wall_s\n1,40,-50,1,1,1\n2,40,-30,1,0,2\n3,40,-60,1,1,3\n");
  const std::vector<CellResult> cells = results();
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].training_successes, 3);
  EXPECT_EQ(cells[0].training_clean_successes, 1);
}

// Of the last ten evaluations, 12 rows in all: the first two are left out,
// and of the 7 landings among the ten, 3 hit an obstacle on the way.
TEST_F(SuiteResultsFilesTest, TheLastTenEvaluationsCountCleanLandingsApart) {
  write("sac", "cell.json", R"({"method": "sac", "kind": "learner", "scene": "env2a", "seed": 1})");
  write("sac", "train/evals.csv",
        "episode,return,success,steps,collided\n25,-9,1,40,0\n50,-9,1,40,0\n75,-50,0,40,1\n100,-30,1,40,0\n"
        "125,-30,1,40,1\n150,-50,0,40,0\n175,-30,1,40,0\n200,-30,1,40,1\n225,-30,1,40,0\n250,-50,0,40,1\n"
        "275,-30,1,40,1\n300,-30,1,40,0\n");
  const std::vector<CellResult> cells = results();
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].evaluations, 12);
  EXPECT_EQ(cells[0].first_landing_episode, 25);
  EXPECT_EQ(cells[0].last10_evaluations_landed, 7);
  EXPECT_EQ(cells[0].last10_evaluations_clean, 4);
}

// evals.csv from before its collided column, or rows of it resumed from a
// training state that did not keep collisions: the clean count is unknown.
TEST_F(SuiteResultsFilesTest, EvaluationsWithoutRecordedCollisionsHaveNoCleanCount) {
  write("sac", "cell.json", R"({"method": "sac", "kind": "learner", "scene": "env2a", "seed": 1})");
  write("sac", "train/evals.csv", "episode,return,success,steps\n25,-30,1,40\n");
  write("ddpg", "cell.json", R"({"method": "ddpg", "kind": "learner", "scene": "env2a", "seed": 1})");
  write("ddpg", "train/evals.csv", "episode,return,success,steps,collided\n25,-30,1,40,\n50,-30,1,40,0\n");
  for (const CellResult& cell : results()) {
    EXPECT_EQ(cell.last10_evaluations_landed, cell.method == "sac" ? 1 : 2) << cell.method;
    EXPECT_TRUE(std::isnan(cell.last10_evaluations_clean)) << cell.method;
  }
}

TEST_F(SuiteResultsFilesTest, ALearnerWithoutACurveHasNoSuccessCountRatherThanZero) {
  write("sac", "cell.json", R"({"method": "sac", "kind": "learner", "scene": "env2a", "seed": 1})");
  const std::vector<CellResult> cells = results();
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_TRUE(std::isnan(cells[0].training_successes));
}

TEST_F(SuiteResultsFilesTest, AFieldOfTheWrongTypeNamesItsFile) {
  write("nlopt-slsqp", "cell.json", R"({"method": "nlopt-slsqp", "kind": "planner", "scene": "env2a", "seed": 1})");
  const auto summary = write("nlopt-slsqp", "eval/summary.json", R"({"success": 1, "return": -30.3})");
  try {
    results();
    FAIL() << "a number where a boolean belongs was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(summary.string()), std::string::npos) << e.what();
  }
}

TEST_F(SuiteResultsFilesTest, ASummaryOfEitherVocabularyReadsAsTheSameLanding) {
  // Committed cells say "success"; eval now writes "landed" and "clean".
  write("old", "cell.json", R"({"method": "old", "kind": "planner", "scene": "env2", "seed": 1, "status": "finished"})");
  write("old", "eval/summary.json", R"({"success": true, "collided": true, "return": -30.3})");
  write("new", "cell.json",
        R"({"method": "new", "kind": "planner", "scene": "env2", "seed": 1, "method_index": 1, "status": "finished"})");
  write("new", "eval/summary.json", R"({"landed": true, "clean": false, "collided": true, "return": -30.3})");
  const std::vector<CellResult> cells = results();
  ASSERT_EQ(cells.size(), 2u);
  for (const CellResult& c : cells) {
    EXPECT_TRUE(c.success) << c.method;
    EXPECT_TRUE(c.collided) << c.method;
  }
}

// env2a flies at v1 = 8 m/s: the default 60° tilt cap holds steady turns up
// to 9.81 tan(60°) / 8 = 2.1 rad/s, and this path turns at 3.0.
TEST_F(SuiteResultsFilesTest, ATiltLimitedVerdictSaysHowHardThePathTurnsAndWhatTheCapHolds) {
  write("nlopt-slsqp", "cell.json",
        R"({"method": "nlopt-slsqp", "kind": "planner", "scene": "env2a", "seed": 1, "status": "finished"})");
  write("nlopt-slsqp", "eval/summary.json",
        R"({"success": false, "collided": false, "return": -60, "track_rms_pos": 1.2, "track_rms_yaw": 0.003,
            "track_max_pos": 3, "track_max_yaw": 0.01, "track_saturated_fraction": 0,
            "track_tilt_limited_fraction": 0.4, "vehicle": "default"})");
  write("nlopt-slsqp", "plan/path.csv",
        "t,x,y,z,psi,psi_dot,tau\n0,20,20,10,3.9,0,0.5\n0.1,19.4,19.4,10,3.9,-3.0,0.5\n0.2,18.8,18.9,10,3.6,1.0,0\n");
  const std::vector<CellResult> cells = results();
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_DOUBLE_EQ(cells[0].path_max_yaw_rate, 3.0);
  ASSERT_TRUE(cells[0].path_x && cells[0].path_y);  // for the top views
  EXPECT_EQ(cells[0].path_x->lo, 18.8);
  EXPECT_EQ(cells[0].path_x->hi, 20.0);
  EXPECT_EQ(cells[0].path_y->lo, 18.9);
  EXPECT_EQ(cells[0].path_y->hi, 20.0);
  const std::string report = read_file(write_suite_report(dir_.path().string()));
  EXPECT_NE(report.find("tilt limit 40% of ticks (the path turns at up to 3.0 rad/s; at 8 m/s the 60° cap holds 2.1 rad/s)"),
            std::string::npos)
      << report;
}

// A MuJoCo cell only trains: its result is run.json's locomotion block and
// timings and evals.csv, none of the UAV fields.
TEST(SuiteResultsTest, AMujocoCellIsReadFromItsRunRecordAndEvaluations) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  testing::TempDir dir;
  const std::filesystem::path cell = dir.path() / "cells" / "sacher" / "mujoco-ant-velocity" / "seed-2";
  std::filesystem::create_directories(cell / "train");
  write_file_atomically((cell / "cell.json").string(),
                        R"({"method": "sacher", "kind": "learner", "name": "sacher", "scene": "mujoco:ant-velocity",
                            "seed": 2, "status": "finished", "ran_on": {"backend": "local", "host": "node3"}})");
  write_file_atomically((cell / "train" / "run.json").string(),
                        R"({"status": "complete", "episodes": 12, "episodes_done": 12,
                            "timings": {"wall_s": 90.5, "update_s": 60.0, "updates": 9000, "env_steps": 10000,
                                        "update_ms_mean": 6.67},
                            "locomotion": {"target_steps": 10000, "steps_done": 10000, "eval_episodes": 5,
                                           "final_eval_return": -210.5, "final_eval_std": 12.25,
                                           "best_eval_return": -190.0, "best_eval_steps": 5000,
                                           "final_velocity_error": 0.75, "env_s": 20.0}})");
  write_file_atomically((cell / "train" / "evals.csv").string(),
                        "env_steps,episode,mean_return,std_return,min_return,max_return,mean_steps,velocity_error\n"
                        "5000,6,-190,1,-191,-189,900,0.8\n10000,12,-210.5,12.25,-220,-200,1000,0.75\n");
  const std::vector<CellResult> results = read_suite_results(dir.path().string());
  ASSERT_EQ(results.size(), 1u);
  const CellResult& r = results[0];
  ASSERT_TRUE(r.locomotion.has_value());
  EXPECT_EQ(r.host, "node3");
  EXPECT_FALSE(r.evaluated);
  const LocomotionCellResult& l = *r.locomotion;
  EXPECT_EQ(l.task, "ant");
  EXPECT_TRUE(l.velocity_goal);
  EXPECT_EQ(l.steps_done, 10000u);
  EXPECT_EQ(l.eval_episodes, 5);
  EXPECT_EQ(l.final_return, -210.5);
  EXPECT_EQ(l.final_return_std, 12.25);
  EXPECT_EQ(l.best_return, -190.0);
  EXPECT_EQ(l.best_steps, 5000u);
  EXPECT_EQ(l.final_velocity_error, 0.75);
  EXPECT_EQ(l.wall_s, 90.5);
  EXPECT_EQ(l.env_s, 20.0);
  EXPECT_EQ(l.updates, 9000u);
  EXPECT_EQ(l.update_ms, 6.67);
  ASSERT_EQ(l.evaluations.size(), 2u);
  EXPECT_EQ(l.evaluations[0].env_steps, 5000u);
  EXPECT_EQ(l.evaluations[0].mean_return, -190.0);
  EXPECT_EQ(l.evaluations[1].velocity_error, 0.75);
  // A UAV training record where a MuJoCo one belongs names its file.
  write_file_atomically((cell / "train" / "run.json").string(), R"({"episodes": 12, "episodes_done": 12, "timings": {"wall_s": 1}})");
  try {
    read_suite_results(dir.path().string());
    FAIL() << "a run.json without its locomotion block was taken for a MuJoCo run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json: no 'locomotion' block"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uavbench
