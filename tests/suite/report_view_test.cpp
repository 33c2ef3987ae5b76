#include <gtest/gtest.h>

#include "report_figures.hpp"
#include "support/temp_dir.hpp"

namespace uavbench::report {
namespace {

using testing::TempDir;

// The scene's default bounds are [-5, 25] in x and y: a span of 30 m, so a
// top view may grow by at most 10 m per side.
TEST(ReportViewTest, PathsInsideTheBoundsKeepTheScenesView) {
  TempDir dir;
  const Bounds bounds;
  const Bounds view = top_view_extent(bounds, {dir.write("p.csv", "t,x,y\n0,20,20\n1,0,0\n2,-4.9,24.9\n")});
  EXPECT_EQ(view, bounds);
}

TEST(ReportViewTest, APathLeavingTheBoundsWidensTheViewInFiveMetreSteps) {
  TempDir dir;
  const Bounds view = top_view_extent(Bounds{}, {dir.write("a.csv", "t,x,y\n0,20,20\n1,-6,10\n"),
                                                  dir.write("b.csv", "x,t,y\n26,0,-5.5\n")});
  EXPECT_DOUBLE_EQ(view.x.lo, -10.0);
  EXPECT_DOUBLE_EQ(view.x.hi, 30.0);
  EXPECT_DOUBLE_EQ(view.y.lo, -10.0);
  EXPECT_DOUBLE_EQ(view.y.hi, 25.0);
}

TEST(ReportViewTest, APathThatFliesFarAwayWidensTheViewByAThirdOfTheSpanAtMost) {
  TempDir dir;
  const Bounds view = top_view_extent(Bounds{}, {dir.write("far.csv", "t,x,y\n0,20,20\n1,-400,90\n")});
  EXPECT_DOUBLE_EQ(view.x.lo, -15.0);
  EXPECT_DOUBLE_EQ(view.x.hi, 25.0);
  EXPECT_DOUBLE_EQ(view.y.lo, -5.0);
  EXPECT_DOUBLE_EQ(view.y.hi, 35.0);
}

}  // namespace
}  // namespace uavbench::report
