#include "uavbench/eval/report/teacher_table.hpp"

#include <gtest/gtest.h>

namespace uavbench::report {
namespace {

DemonstrationRecord demonstration(const std::string& source, double training_return, bool landed, bool collided) {
  DemonstrationRecord d;
  d.source = source;
  d.episode_return = training_return;
  d.landed = landed;
  d.collided = collided;
  return d;
}

CellResult taught_cell(std::uint64_t seed, double final_return, bool landed, bool collided,
                       std::vector<DemonstrationRecord> demonstrations) {
  CellResult r;
  r.kind = "learner";
  r.scene = "env2";
  r.method = "sacher+ompl-rrt";
  r.seed = seed;
  r.evaluated = true;
  r.success = landed;
  r.collided = collided;
  r.total_return = final_return;
  r.demonstrations = std::move(demonstrations);
  return r;
}

TEST(TeacherTableTest, ALearnerBeatsItsTeacherOnlyByLandingCleanAboveIt) {
  const DemonstrationRecord rrt = demonstration("planner:ompl-rrt", -60.0, true, false);
  const std::vector<CellResult> cells = {
      taught_cell(1, -29.4, true, false, {rrt}),   // above it, clean: better
      taught_cell(2, -25.0, true, true, {rrt}),    // above it, but through a cylinder: not
      taught_cell(3, -61.0, true, false, {rrt}),   // clean, below it: not
  };
  std::string csv;
  const std::string md = teacher_section(cells, &csv);
  EXPECT_NE(md.find("`sacher+ompl-rrt` on env2: better than its teacher on 1 of 3 seeds"), std::string::npos) << md;
  EXPECT_NE(md.find("| sacher+ompl-rrt | 1 | planner:ompl-rrt | -60.000 | lands clean | -29.400 | lands clean | 30.600 | yes |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 2 | planner:ompl-rrt | -60.000 | lands clean | -25.000 | lands, collides | 35.000 | no |"), std::string::npos)
      << md;
  EXPECT_NE(csv.find("env2,sacher+ompl-rrt,3,\"planner:ompl-rrt\",-60,1,-61,1,0,\"planner:ompl-rrt\"\n"), std::string::npos)
      << csv;
}

TEST(TeacherTableTest, LandingCleanWhereTheTeacherDoesNotIsBetterAndMissingNeverIs) {
  const DemonstrationRecord scraping = demonstration("planner:ompl-rrt", -20.0, true, true);
  const std::vector<CellResult> cells = {
      taught_cell(1, -45.0, true, false, {scraping}),  // clean, far below it: better, the teacher collides
      taught_cell(2, -10.0, false, false, {scraping}),  // above it, but misses the square: not
  };
  std::string csv;
  const std::string md = teacher_section(cells, &csv);
  EXPECT_NE(md.find("better than its teacher on 1 of 2 seeds"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | planner:ompl-rrt | -20.000 | lands, collides | -45.000 | lands clean | -25.000 | yes |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 2 | planner:ompl-rrt | -20.000 | lands, collides | -10.000 | misses | 10.000 | no |"),
            std::string::npos)
      << md;
}

TEST(TeacherTableTest, TheTeachersReturnIsTheOneOnTheScenesOwnAndTheBestCleanOne) {
  // Replayed among widened cylinders the demonstration scored -31, on the
  // scene's own -29.2: the learner's -29.3 is below the teacher, not above.
  DemonstrationRecord widened = demonstration("planner:nlopt-slsqp", -31.0, true, false);
  widened.on_scene = DemonstrationRecord::SceneReplay{-29.2, true, false};
  // A higher return that collides is not the teacher.
  const DemonstrationRecord colliding = demonstration("my \"best\".csv", -20.0, true, true);
  std::string csv;
  const std::string md = teacher_section({taught_cell(1, -29.3, true, false, {colliding, widened})}, &csv);
  EXPECT_NE(md.find("| 1 | planner:nlopt-slsqp | -29.200 | lands clean | -29.300 | lands clean | -0.100 | no |"),
            std::string::npos)
      << md;
  // The CSV names the teacher and, after it, every demonstration, quotes doubled.
  EXPECT_NE(csv.find(",\"planner:nlopt-slsqp\",-29.2,1,-29.3,1,0,\"my \"\"best\"\".csv, planner:nlopt-slsqp\"\n"),
            std::string::npos)
      << csv;
}

TEST(TeacherTableTest, ALearnerWithoutDemonstrationsHasNoSection) {
  std::string csv = "stale";
  EXPECT_EQ(teacher_section({taught_cell(1, -29.3, true, false, {})}, &csv), "");
  EXPECT_EQ(csv, "");
}

}  // namespace
}  // namespace uavbench::report
