// The teacher of a demonstration library: a planner spec or a chain A+B,
// each answer scored by replay, the better clean one kept, and a failure
// recorded with why.
#include "uavbench/eval/suite/demonstration_teacher.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::eval {
namespace {

using testing::TempDir;

// Stopped by its evaluation count, not by the clock: the same answer on any machine.
constexpr const char* kPolish = "nlopt-slsqp:60:starts=1:max_evaluations=40:refine=false";

TEST(DemonstrationTeacherTest, ABadSpecIsOneLineNamingTheTeacher) {
  for (const std::string spec : {"", "no-such-planner:5", "ompl-sst:-1", "ompl-sst:5:no_such_setting=1", "ompl-sst:5+",
                                 "ompl-sst:5+ompl-rrt:5", "ompl-sst:5+nlopt-slsqp:5:warm_start=x.csv",
                                 "ompl-sst:1+nlopt-slsqp:1+nlopt-mma:1"}) {
    try {
      DemonstrationTeacher teacher(spec);
      ADD_FAILURE() << "accepted '" << spec << "'";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("--teacher " + spec + ":", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what.find("--demonstrations"), std::string::npos) << what;
    }
  }
  EXPECT_FALSE(DemonstrationTeacher("ompl-sst:5").chained());
  EXPECT_TRUE(DemonstrationTeacher("ompl-sst:5:goal_bias=0.1+nlopt-slsqp:10").chained());
}

TEST(DemonstrationTeacherTest, AFailedAnswerIsRecordedWithItsReason) {
  TempDir scratch;
  const Scene scene = load_scene("env2-random");
  const DemonstrationTeacher teacher("zero-torque");
  int failures = 0;
  for (int index = 0; index < 8; ++index) {
    const Query query = library_query(scene, 5, index);
    const TeacherAnswer answer = teacher.answer(scene, query, library_query_seed(5, index), scratch.path());
    const Flight flight = fly(scene, query.start, query.goal, {});
    EXPECT_EQ(answer.entry.landed, flight.success);
    EXPECT_EQ(answer.entry.collided, flight.collided);
    EXPECT_EQ(answer.entry.total_return, flight.total_return);
    if (answer.entry.clean) continue;
    ++failures;
    EXPECT_TRUE(answer.entry.kept.empty());
    EXPECT_TRUE(answer.path.empty());
    EXPECT_EQ(answer.entry.message.rfind("zero-torque: ", 0), 0u) << answer.entry.message;
    EXPECT_NE(answer.entry.message.find(flight.success ? "collides" : "does not land"), std::string::npos) << answer.entry.message;
  }
  EXPECT_GT(failures, 0) << "a straight flight from a random heading must miss some goals";
}

TEST(DemonstrationTeacherTest, TheChainKeepsTheBetterCleanAnswerAndSaysWhichOne) {
  TempDir scratch;
  const Scene scene = load_scene("env1-random");
  const DemonstrationTeacher teacher(std::string("ompl-rrt:30+") + kPolish);
  int kept_second = 0;
  for (int index = 0; index < 3; ++index) {
    const Query query = library_query(scene, 2, index);
    const TeacherAnswer answer = teacher.answer(scene, query, library_query_seed(2, index), scratch.path());
    const LibraryEntry& e = answer.entry;
    ASSERT_EQ(e.first.planner, "ompl-rrt");
    ASSERT_EQ(e.second.planner, "nlopt-slsqp");
    ASSERT_TRUE(e.first.clean || e.second.clean) << e.message;
    ASSERT_TRUE(e.clean);
    // The kept one is the clean stage of the higher replayed return (the first on a tie).
    const bool second_better = e.second.clean && (!e.first.clean || e.second.total_return > e.first.total_return);
    EXPECT_EQ(e.kept, second_better ? "nlopt-slsqp" : "ompl-rrt");
    EXPECT_EQ(e.total_return, second_better ? e.second.total_return : e.first.total_return);
    EXPECT_EQ(e.planning_time_s, e.first.planning_time_s + e.second.planning_time_s);
    // The kept path replays to the entry's score.
    const Flight again = replay(scene_for_query(scene, query), answer.path);
    EXPECT_EQ(again.total_return, e.total_return);
    EXPECT_TRUE(again.success && !again.collided);
    kept_second += second_better ? 1 : 0;
  }
  EXPECT_GT(kept_second, 0) << "NLopt, warm-started from RRT's first landing, should improve at least one of three";
  // The warm-start file is gone.
  EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));
}

}  // namespace
}  // namespace uavbench::eval
