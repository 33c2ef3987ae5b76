#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/suite_progress.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;

constexpr double kSecondsTolerance = 1e-9;

RunningCellProgress trainer(int done, int episodes, double wall_s) {
  RunningCellProgress cell;
  cell.dir = "cells/sac/env1/seed-1";
  cell.learner = true;
  cell.episodes_done = done;
  cell.episodes = episodes;
  cell.train_wall_s = wall_s;
  return cell;
}

FinishedCellTime learner(int episodes, double train_s, double rest_s = 0.0) { return {true, episodes, train_s, rest_s}; }
FinishedCellTime planner(double wall_s) { return {false, 0, 0.0, wall_s}; }

std::vector<PendingCell> learners(int count, int episodes) { return std::vector<PendingCell>(count, {true, episodes}); }
std::vector<PendingCell> planners(int count) { return std::vector<PendingCell>(count, {false, 0}); }

double eta(const std::vector<FinishedCellTime>& finished, const SuiteWorkLeft& left, int jobs) {
  const std::optional<double> s = estimate_remaining_s(finished, left, jobs);
  EXPECT_TRUE(s.has_value());
  return s.value_or(-1.0);
}

TEST(SuiteProgressTest, LearnersAndPlannersAreTimedApart) {
  // Learners of 1000 s (10 s an episode) and planners of 10 s finished; 2
  // learners and 10 planners to go on 2 workers: one learner each, the
  // planners after them. One mean cell time (4040 / 6 s) would say 4040 s.
  const std::vector<FinishedCellTime> finished = {learner(100, 900),  learner(100, 1100), planner(5),
                                                  planner(15), planner(10), planner(10)};
  SuiteWorkLeft left;
  left.pending = learners(2, 100);
  for (const PendingCell& p : planners(10)) left.pending.push_back(p);
  EXPECT_NEAR(eta(finished, left, 2), 1000.0 + 5 * 10.0, kSecondsTolerance);
}

TEST(SuiteProgressTest, ALongCellLeftAloneIsNotSharedBetweenWorkers) {
  // Two trainers 100 s from done and one learner to go: it runs on one
  // worker after them, 1100 s, not (100 + 100 + 1000) / 2 = 600 s.
  SuiteWorkLeft left;
  left.running = {trainer(190, 200, 1900.0), trainer(190, 200, 1900.0)};
  left.pending = learners(1, 100);
  EXPECT_NEAR(eta({learner(100, 1000)}, left, 2), 1100.0, kSecondsTolerance);
  // More workers than cells: three learners side by side, 1000 s.
  left = {};
  left.pending = learners(3, 100);
  EXPECT_NEAR(eta({learner(100, 1000)}, left, 8), 1000.0, kSecondsTolerance);
}

TEST(SuiteProgressTest, LearnersAreTimedByTheirEpisodes) {
  // 2 s an episode from a 2000-episode run; an 800-episode learner is 1600 s,
  // plus the replay and tracking after training that finished learners had.
  SuiteWorkLeft left;
  left.pending = learners(1, 800);
  EXPECT_NEAR(eta({learner(2000, 4000, 30)}, left, 1), 1600.0 + 30.0, kSecondsTolerance);
}

TEST(SuiteProgressTest, ARunningTrainerIsTimedByItsOwnPace) {
  // 500 of 2000 episodes in 300 s: 900 s to go, whatever the other cells took.
  SuiteWorkLeft left;
  left.running = {trainer(500, 2000, 300.0)};
  EXPECT_NEAR(eta({learner(100, 100)}, left, 2), 900.0, kSecondsTolerance);
  // With nothing finished yet, its pace also sizes the learners to come:
  // 1200 s a run; one of them on the free worker, the other after the first.
  left.pending = learners(2, 2000);
  EXPECT_NEAR(eta({}, left, 2), 900.0 + 1200.0, kSecondsTolerance);
}

TEST(SuiteProgressTest, ARunningPlannerIsTimedByTheFinishedOnes) {
  RunningCellProgress running_planner;
  running_planner.dir = "cells/ompl-rrt/env1/seed-1";
  running_planner.elapsed_s = 4.0;
  SuiteWorkLeft left;
  left.running = {running_planner};
  EXPECT_NEAR(eta({planner(10)}, left, 1), 6.0, kSecondsTolerance);
  left.running[0].elapsed_s = 25.0;  // slower than the others: not negative
  EXPECT_NEAR(eta({planner(10)}, left, 1), 0.0, kSecondsTolerance);
  EXPECT_NEAR(eta({planner(10)}, left, 0), 0.0, kSecondsTolerance);  // jobs <= 0 counts as one
}

TEST(SuiteProgressTest, NoEstimateWhileAKindToRunHasNoTime) {
  SuiteWorkLeft left;
  left.pending = planners(1);
  EXPECT_FALSE(estimate_remaining_s({learner(100, 100)}, left, 1).has_value());
  left = {};
  left.running = {trainer(-1, 2000, 0.0)};  // started, not reported yet
  EXPECT_FALSE(estimate_remaining_s({}, left, 1).has_value());
  EXPECT_NEAR(eta({learner(100, 100)}, left, 1), 2000.0, kSecondsTolerance);
}

class SuiteProgressFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("uavbench_suite_progress_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "train");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { write_file_atomically((dir_ / name).string(), text); }
  fs::path dir_;
};

TEST_F(SuiteProgressFilesTest, AFinishedLearnerIsTimedFromEverySessionOfItsTraining) {
  // The train step's own 50 s saw only the last session; run.json has all 1000 s.
  write("cell.json", R"({"kind": "learner", "steps": [{"step": "train", "wall_s": 50},
                         {"step": "eval", "wall_s": 20}]})");
  write("train/run.json", R"({"episodes": 2000, "episodes_done": 2000, "timings": {"wall_s": 1000}})");
  const std::optional<FinishedCellTime> time = read_finished_cell_time(dir_);
  ASSERT_TRUE(time.has_value());
  EXPECT_TRUE(time->learner);
  EXPECT_EQ(time->episodes, 2000);
  EXPECT_DOUBLE_EQ(time->train_s, 1000.0);
  EXPECT_DOUBLE_EQ(time->rest_s, 20.0);
}

TEST_F(SuiteProgressFilesTest, UnreadableFilesGiveNoTime) {
  EXPECT_FALSE(read_finished_cell_time(dir_).has_value());  // no cell.json
  write("cell.json", R"({"kind": "learner", "steps": [{"step": "train", "wall_s": 50}]})");
  EXPECT_FALSE(read_finished_cell_time(dir_).has_value());  // no run.json
  write("train/run.json", "{ not json");
  EXPECT_FALSE(read_finished_cell_time(dir_).has_value());
  RunningCellProgress cell = trainer(-1, 2000, 0.0);
  read_training_progress(dir_, cell);
  EXPECT_EQ(cell.episodes_done, -1);
  // A run.json without its wall time leaves every field as it was.
  write("train/run.json", R"({"episodes": 3000, "episodes_done": 10})");
  read_training_progress(dir_, cell);
  EXPECT_EQ(cell.episodes_done, -1);
  EXPECT_EQ(cell.episodes, 2000);
  write("train/run.json", R"({"episodes": 3000, "episodes_done": 10, "timings": {"wall_s": 7.5}})");
  read_training_progress(dir_, cell);
  EXPECT_EQ(cell.episodes_done, 10);
  EXPECT_EQ(cell.episodes, 3000);
  EXPECT_DOUBLE_EQ(cell.train_wall_s, 7.5);
}

// A MuJoCo learner is counted in environment steps (docs/suites.md,
// "MuJoCo tasks"): its pace per step says nothing of a UAV learner's per
// episode, and the other way round.
TEST(SuiteProgressTest, MujocoLearnersAreTimedByTheirStepsApartFromUavLearners) {
  FinishedCellTime mujoco;
  mujoco.learner = true;
  mujoco.steps = 100000;
  mujoco.train_s = 500.0;  // 5 ms a step
  SuiteWorkLeft left;
  PendingCell pending;
  pending.learner = true;
  pending.steps = 1000000;
  left.pending = {pending};
  EXPECT_NEAR(eta({mujoco, learner(100, 1000, 30)}, left, 1), 5000.0, kSecondsTolerance);
  // The UAV learner to come is timed by the UAV learners: 10 s an episode plus its 30 s of eval.
  left.pending = learners(1, 10);
  EXPECT_NEAR(eta({mujoco, learner(100, 1000, 30)}, left, 1), 130.0, kSecondsTolerance);
  // Only a MuJoCo learner has finished: no pace for a UAV learner yet.
  EXPECT_FALSE(estimate_remaining_s({mujoco}, left, 1).has_value());
}

TEST(SuiteProgressTest, ARunningMujocoTrainerIsTimedByItsOwnSteps) {
  // 200,000 of 1,000,000 steps in 1000 s: 4000 s to go; with nothing
  // finished its pace sizes the MuJoCo learner to come, 5000 s.
  RunningCellProgress running = trainer(40, 40, 1000.0);
  running.dir = "cells/sac/mujoco-hopper/seed-1";
  running.steps_done = 200000;
  running.steps = 1000000;
  SuiteWorkLeft left;
  left.running = {running};
  EXPECT_NEAR(eta({}, left, 1), 4000.0, kSecondsTolerance);
  PendingCell pending;
  pending.learner = true;
  pending.steps = 1000000;
  left.pending = {pending};
  EXPECT_NEAR(eta({}, left, 2), 5000.0, kSecondsTolerance);
  EXPECT_EQ(describe_running_cell(running), "sac/mujoco-hopper/seed-1 step 200000/1000000");
}

TEST_F(SuiteProgressFilesTest, AMujocoRunReportsItsStepsAndIsTimedByThem) {
  write("train/run.json", R"({"episodes": 31, "episodes_done": 31, "timings": {"wall_s": 12.5},
                              "locomotion": {"target_steps": 600, "steps_done": 400}})");
  RunningCellProgress cell;
  cell.learner = true;
  read_training_progress(dir_, cell);
  EXPECT_EQ(cell.steps_done, 400u);
  EXPECT_EQ(cell.steps, 600u);
  cell.dir = "cells/td3/mujoco-ant/seed-2";
  EXPECT_EQ(describe_running_cell(cell), "td3/mujoco-ant/seed-2 step 400/600");
  // Finished: timed per step, its episodes (whatever the task made them) not counted.
  write("cell.json", R"({"kind": "learner", "steps": [{"step": "train", "wall_s": 3}]})");
  write("train/run.json", R"({"episodes": 31, "episodes_done": 31, "timings": {"wall_s": 12.5},
                              "locomotion": {"target_steps": 600, "steps_done": 600}})");
  const std::optional<FinishedCellTime> time = read_finished_cell_time(dir_);
  ASSERT_TRUE(time.has_value());
  EXPECT_EQ(time->steps, 600u);
  EXPECT_EQ(time->episodes, 0);
  EXPECT_DOUBLE_EQ(time->train_s, 12.5);
}

TEST(SuiteProgressTest, DescribesARunningCell) {
  EXPECT_EQ(describe_running_cell(trainer(1125, 2000, 1.0)), "sac/env1/seed-1 episode 1125/2000");
  RunningCellProgress planner;
  planner.dir = "cells/ompl-rrt/env2/seed-3";
  EXPECT_EQ(describe_running_cell(planner), "ompl-rrt/env2/seed-3");
}

}  // namespace
}  // namespace uavbench
