// The training log's tables, byte for byte, for each environment kind: the
// columns it declares (and the optional ones, only when they apply), and
// how each cell is written (flags as 0/1, unknowns blank, doubles shortest).

#include <gtest/gtest.h>

#include <limits>

#include "uavbench/rl/training/training_log.hpp"

namespace uavbench::rl {
namespace {

TEST(TrainingLogTest, UavCurveShowsRandomStartOnlyWhenTheRunExplores) {
  const std::vector<CurveRow> rows = {{1, 40, -12.5, false, true, true, 0.25}, {2, 7, 3.0, true, false, false, 1.5}};
  TableColumns paper;
  TableColumns exploring;
  exploring.random_start = true;
  EXPECT_EQ(curve_csv(rows, paper),
            "episode,steps,return,success,collided,wall_s\n1,40,-12.5,0,1,0.25\n2,7,3,1,0,1.5\n");
  EXPECT_EQ(curve_csv(rows, exploring),
            "episode,steps,return,success,collided,random_start,wall_s\n1,40,-12.5,0,1,1,0.25\n2,7,3,1,0,0,1.5\n");
}

TEST(TrainingLogTest, UavEvalsLeaveAnUnknownCollisionBlank) {
  const std::vector<EvalRow> rows = {{10, -1.25, false, 300, std::nullopt}, {20, 4.5, true, 90, true}};
  EXPECT_EQ(evals_csv(rows, TableColumns{}), "episode,return,success,steps,collided\n10,-1.25,0,300,\n20,4.5,1,90,1\n");
}

TEST(TrainingLogTest, MujocoCurveShowsTheGoalOnlyOnVelocityGoalTasks) {
  CurveRow row;
  row.episode = 3;
  row.steps = 1000;
  row.env_steps = 2500;
  row.episode_return = 812.75;
  row.terminated = true;
  row.goal = 1.5;
  row.mean_velocity = 0.125;
  row.wall_s = 9.5;
  TableColumns plain;
  plain.counted_in_steps = true;
  plain.mean_velocity = true;
  TableColumns velocity_goal = plain;
  velocity_goal.goal = true;
  EXPECT_EQ(curve_csv({row}, plain),
            "episode,steps,env_steps,return,terminated,mean_velocity,wall_s\n3,1000,2500,812.75,1,0.125,9.5\n");
  EXPECT_EQ(curve_csv({row}, velocity_goal),
            "episode,steps,env_steps,return,terminated,goal,mean_velocity,wall_s\n"
            "3,1000,2500,812.75,1,1.5,0.125,9.5\n");
}

TEST(TrainingLogTest, MujocoEvalsShowTheVelocityErrorOnlyOnVelocityGoalTasks) {
  EvalRow row;
  row.env_steps = 5000;
  row.episode = 6;
  row.episode_return = 100.5;
  row.std_return = 2.25;
  row.min_return = 98;
  row.max_return = 103;
  row.mean_steps = 999.5;
  row.velocity_error = 0.375;
  TableColumns plain;
  plain.counted_in_steps = true;
  TableColumns velocity_goal = plain;
  velocity_goal.goal = true;
  EXPECT_EQ(evals_csv({row}, plain),
            "env_steps,episode,mean_return,std_return,min_return,max_return,mean_steps\n"
            "5000,6,100.5,2.25,98,103,999.5\n");
  EXPECT_EQ(evals_csv({row}, velocity_goal),
            "env_steps,episode,mean_return,std_return,min_return,max_return,mean_steps,velocity_error\n"
            "5000,6,100.5,2.25,98,103,999.5,0.375\n");
}

TEST(TrainingLogTest, LossesLeaveUnmeasuredNumbersBlank) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<LossRow> rows = {{1, 4, 0.5, nan, 0.25, nan, nan}};
  EXPECT_EQ(losses_csv(rows), "episode,updates,critic_loss,actor_loss,alpha,q,cloned\n1,4,0.5,,0.25,,\n");
}

}  // namespace
}  // namespace uavbench::rl
