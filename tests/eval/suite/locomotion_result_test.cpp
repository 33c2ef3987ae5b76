// Reading a MuJoCo cell's training files for the report: the evaluations,
// a velocity goal's training episodes, and one error line for a file that
// is not what the trainer writes.
#include "uavbench/eval/suite/locomotion_result.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"

namespace uavbench {
namespace {

using testing::TempDir;

const char* kEvals =
    "env_steps,episode,mean_return,std_return,min_return,max_return,mean_steps,velocity_error\n"
    "10000,40,-120.5,3,-125,-110,87.5,0.75\n"
    "20000,61,410.25,8,400,420,1000,0.25\n";
const char* kCurve =
    "episode,steps,env_steps,return,terminated,goal,mean_velocity,wall_s\n"
    "1,16,16,-5.0,1,1.5,-0.25,0.001\n"
    "2,1000,1016,900.0,0,0.5,0.375,2.5\n";

TEST(LocomotionResultTest, AVelocityGoalsEvaluationsAndTrainingEpisodes) {
  TempDir dir;
  dir.write("evals.csv", kEvals);
  dir.write("curve.csv", kCurve);
  const LocomotionCellResult r = read_locomotion_result(dir.path(), "mujoco:walker2d-velocity");
  EXPECT_EQ(r.task, "walker2d");
  EXPECT_TRUE(r.velocity_goal);
  ASSERT_EQ(r.evaluations.size(), 2u);
  EXPECT_EQ(r.evaluations[1].env_steps, 20000u);
  EXPECT_DOUBLE_EQ(r.evaluations[1].mean_return, 410.25);
  EXPECT_DOUBLE_EQ(r.evaluations[0].velocity_error, 0.75);
  EXPECT_DOUBLE_EQ(r.final_mean_steps(), 1000.0);
  ASSERT_EQ(r.goal_episodes.size(), 2u);
  EXPECT_EQ(r.goal_episodes[0].env_steps, 16u);
  EXPECT_DOUBLE_EQ(r.goal_episodes[0].goal, 1.5);
  EXPECT_DOUBLE_EQ(r.goal_episodes[0].mean_velocity, -0.25);
  EXPECT_TRUE(r.goal_episodes[0].terminated);
  EXPECT_FALSE(r.goal_episodes[1].terminated);
  EXPECT_TRUE(std::isnan(r.final_return)) << "no run.json: missing, not zero";
}

TEST(LocomotionResultTest, AStandardTaskKeepsNoGoalEpisodes) {
  TempDir dir;
  dir.write("curve.csv", "episode,steps,env_steps,return,terminated,mean_velocity,wall_s\n1,20,20,3.0,1,0.5,0.01\n");
  const LocomotionCellResult r = read_locomotion_result(dir.path(), "mujoco:hopper");
  EXPECT_FALSE(r.velocity_goal);
  EXPECT_TRUE(r.goal_episodes.empty());
}

TEST(LocomotionResultTest, ABadRowIsOneErrorNamingTheFileAndLine) {
  TempDir dir;
  dir.write("curve.csv", std::string(kCurve) + "3,5,-7,1.0,1,0.5,0.1,3\n");
  try {
    read_locomotion_result(dir.path(), "mujoco:hopper-velocity");
    FAIL() << "a negative step count was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("curve.csv:4: env_steps -7 is not a step count"), std::string::npos) << e.what();
  }
  dir.write("curve.csv", "episode,steps,env_steps,return,terminated,goal,wall_s\n1,16,16,-5.0,1,1.5,0.001\n");
  try {
    read_locomotion_result(dir.path(), "mujoco:hopper-velocity");
    FAIL() << "a curve without mean_velocity was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("curve.csv:1: missing column 'mean_velocity'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uavbench
