#include <gtest/gtest.h>

#include "uavbench/eval/suite_progress.hpp"

namespace uavbench {
namespace {

RunningCellProgress trainer(int done, int episodes, double wall_s) {
  RunningCellProgress cell;
  cell.dir = "cells/sac/env1/seed-1";
  cell.learner = true;
  cell.episodes_done = done;
  cell.episodes = episodes;
  cell.train_wall_s = wall_s;
  return cell;
}

TEST(SuiteProgressTest, LearnersAndPlannersAreTimedApart) {
  // 2 learners of 1000 s and 4 planners of 10 s finished; 3 learners and 10
  // planners to go on 2 workers: (3 * 1000 + 10 * 10) / 2 = 1550 s. One mean
  // cell time (4040 / 6 s) would say 4377 s.
  const std::vector<FinishedCellTime> finished = {{true, 900}, {true, 1100}, {false, 5},
                                                  {false, 15}, {false, 10},  {false, 10}};
  SuiteWorkLeft left;
  left.pending_learners = 3;
  left.pending_planners = 10;
  EXPECT_NEAR(*estimate_remaining_s(finished, left, 2), 1550.0, 1e-9);
}

TEST(SuiteProgressTest, ARunningTrainerIsTimedByItsOwnPace) {
  // 500 of 2000 episodes in 300 s: 900 s to go, whatever the other cells took.
  SuiteWorkLeft left;
  left.running = {trainer(500, 2000, 300.0)};
  EXPECT_NEAR(*estimate_remaining_s({{true, 100.0}}, left, 2), 900.0, 1e-9);
  // With nothing finished yet, its pace also sizes the learners to come:
  // 1200 s a run, so (900 + 2 * 1200) / 2.
  left.pending_learners = 2;
  EXPECT_NEAR(*estimate_remaining_s({}, left, 2), 1650.0, 1e-9);
}

TEST(SuiteProgressTest, NoScheduleEndsBeforeItsLongestRunningCell) {
  SuiteWorkLeft left;
  left.running = {trainer(100, 200, 1000.0)};
  EXPECT_NEAR(*estimate_remaining_s({}, left, 8), 1000.0, 1e-9);  // not 1000 / 8
}

TEST(SuiteProgressTest, NoEstimateWhileAKindToRunHasNoTime) {
  SuiteWorkLeft left;
  left.pending_planners = 1;
  EXPECT_FALSE(estimate_remaining_s({{true, 100.0}}, left, 1).has_value());
  left = {};
  left.running = {trainer(-1, 0, 0.0)};  // started, not reported yet
  EXPECT_FALSE(estimate_remaining_s({}, left, 1).has_value());
  EXPECT_TRUE(estimate_remaining_s({{true, 100.0}}, left, 1).has_value());
}

TEST(SuiteProgressTest, DescribesARunningCell) {
  EXPECT_EQ(describe_running_cell(trainer(1125, 2000, 1.0)), "sac/env1/seed-1 episode 1125/2000");
  RunningCellProgress planner;
  planner.dir = "cells/ompl-rrt/env2/seed-3";
  EXPECT_EQ(describe_running_cell(planner), "ompl-rrt/env2/seed-3");
}

}  // namespace
}  // namespace uavbench
