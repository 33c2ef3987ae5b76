#include <gtest/gtest.h>

#include "uavbench/eval/report/report_figures.hpp"

namespace uavbench::report {
namespace {

// A cell whose final path spans `x` and `y`.
CellResult path_over(Range x, Range y) {
  CellResult c;
  c.path_x = x;
  c.path_y = y;
  return c;
}

// The scene's default bounds are [-5, 25] in x and y: a span of 30 m, so a
// top view may grow by at most 10 m per side.
TEST(ReportViewTest, PathsInsideTheBoundsKeepTheScenesView) {
  const Bounds bounds;
  const CellResult inside = path_over({-4.9, 20}, {0, 24.9});
  EXPECT_EQ(top_view_extent(bounds, {&inside}), bounds);
}

TEST(ReportViewTest, APathLeavingTheBoundsWidensTheViewInFiveMetreSteps) {
  const CellResult a = path_over({-6, 20}, {10, 20});
  const CellResult b = path_over({26, 26}, {-5.5, -5.5});
  const CellResult no_path;  // a cell without a path.csv widens nothing
  const Bounds view = top_view_extent(Bounds{}, {&a, &b, &no_path});
  EXPECT_DOUBLE_EQ(view.x.lo, -10.0);
  EXPECT_DOUBLE_EQ(view.x.hi, 30.0);
  EXPECT_DOUBLE_EQ(view.y.lo, -10.0);
  EXPECT_DOUBLE_EQ(view.y.hi, 25.0);
}

TEST(ReportViewTest, APathThatFliesFarAwayWidensTheViewByAThirdOfTheSpanAtMost) {
  const CellResult far = path_over({-400, 20}, {20, 90});
  const Bounds view = top_view_extent(Bounds{}, {&far});
  EXPECT_DOUBLE_EQ(view.x.lo, -15.0);
  EXPECT_DOUBLE_EQ(view.x.hi, 25.0);
  EXPECT_DOUBLE_EQ(view.y.lo, -5.0);
  EXPECT_DOUBLE_EQ(view.y.hi, 35.0);
}

}  // namespace
}  // namespace uavbench::report
