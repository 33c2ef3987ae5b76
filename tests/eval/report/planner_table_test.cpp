#include "uavbench/eval/report/planner_table.hpp"

#include <gtest/gtest.h>

namespace uavbench::report {
namespace {

CellResult planner_cell(const std::string& scene, const std::string& method, bool clean, double ret,
                        double planning_s, double first_s, const std::string& status) {
  CellResult r;
  r.kind = "planner";
  r.scene = scene;
  r.method = method;
  r.evaluated = true;
  r.success = clean;
  r.collided = false;
  r.total_return = ret;
  r.min_clearance = 0.5;
  r.planning_time_s = planning_s;
  r.time_to_first_solution_s = first_s;
  r.plan_status = status;
  return r;
}

TEST(PlannerTableTest, ReturnStatisticsAreOverCleanLandingsAndTimesOverAllSeeds) {
  std::vector<CellResult> cells = {
      planner_cell("env2", "ompl-sst", true, -30.0, 10.0, 0.02, "exact"),
      planner_cell("env2", "ompl-sst", true, -29.0, 10.0, 0.04, "exact"),
      // A landing through an obstacle is not clean: its return does not count.
      planner_cell("env2", "ompl-sst", false, -20.0, 10.0, 0.06, "approximate"),
  };
  cells[2].success = true;
  cells[2].collided = true;
  std::string csv;
  const std::string md = planner_section(cells, &csv);
  EXPECT_NE(md.find("| ompl-sst | 2/3 | -29.500 | -29.000 | 0.500 | 10.00 | 0.04 | – | approximate 1, exact 2 |"),
            std::string::npos)
      << md;
  EXPECT_NE(csv.find("env2,ompl-sst,3,2,-29.5,-29,0.5,10,0.04,,\"approximate 1, exact 2\"\n"), std::string::npos) << csv;
}

TEST(PlannerTableTest, LearnersAloneGiveNoSection) {
  CellResult learner;
  learner.kind = "learner";
  std::string csv = "stale";
  EXPECT_EQ(planner_section({learner}, &csv), "");
  EXPECT_EQ(csv, "");
}

TEST(PlannerTableTest, ScenesAndPlannersKeepTheSuiteOrder) {
  const std::vector<CellResult> cells = {
      planner_cell("env2", "b", true, -30.0, 1.0, 1.0, "exact"),
      planner_cell("env1", "a", true, -29.0, 1.0, 1.0, "exact"),
      planner_cell("env1", "b", true, -29.0, 1.0, 1.0, "exact"),
  };
  std::string csv;
  const std::string md = planner_section(cells, &csv);
  EXPECT_LT(md.find("### env2"), md.find("### env1"));
  EXPECT_LT(csv.find("env1,b,"), csv.find("env1,a,"));
}

}  // namespace
}  // namespace uavbench::report
