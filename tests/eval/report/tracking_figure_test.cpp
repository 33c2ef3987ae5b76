// The suite report's tracking figure draws only what results/ keep: each
// method's lowest seed when it is at most kLastTrackingFigureSeed (the
// tracking.csv that .gitignore keeps), and names the methods it leaves out.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/report/report_figures.hpp"
#include "uavbench/eval/suite/suite_results.hpp"
#include "support/fake_suite.hpp"
#include "support/temp_dir.hpp"

namespace uavbench::report {
namespace {

namespace fs = std::filesystem;
using testing::FakeCell;
using testing::TempDir;
using testing::write_finished_cell;

void write_tracking(const fs::path& root, const FakeCell& c) {
  const fs::path cell = root / "cells" / c.method / c.scene / ("seed-" + std::to_string(c.seed));
  write_file_atomically(kEvalTrackingFile.in_cell(cell).string(), "t,pos_error,yaw_error\n0,0.001,0.01\n0.02,0.002,0.02\n");
}

TEST(TrackingFigureTest, AMethodWhoseLowestSeedKeepsNoTrackingIsLeftOutAndNamed) {
  TempDir dir;
  const fs::path root = dir.file("suite");
  const FakeCell sac{"sac", "learner", "env2", 1, 0, 0};
  const FakeCell sacher{"sacher", "learner", "env2", kLastTrackingFigureSeed + 1, 1, 0};
  for (const FakeCell& c : {sac, sacher}) {
    write_finished_cell(root, c);
    write_tracking(root, c);  // on disk, as an ignored file is in a working tree
  }
  const fs::path out = dir.file("report");
  const std::string md = figures_section(root, out, read_suite_results(root.string()));
  ASSERT_NE(md.find("figures/tracking_env2.png"), std::string::npos) << md;
  const std::string script = read_file((out / "figures" / "data" / "tracking_env2.svg.gp").string());
  EXPECT_NE(script.find("cells/sac/env2/seed-1/eval/tracking.csv"), std::string::npos) << script;
  EXPECT_EQ(script.find("cells/sacher/env2/seed-2/eval/tracking.csv"), std::string::npos) << script;
  EXPECT_NE(script.find("not drawn (lowest seed > 1, no tracking kept): sacher"), std::string::npos)
      << script;
}

TEST(TrackingFigureTest, SeedZeroIsDrawnAndTheTitleIsTheOneLineItWasWhenNoneIsLeftOut) {
  TempDir dir;
  const fs::path root = dir.file("suite");
  const FakeCell planner{"ompl-sst", "planner", "env2", 0, 0, 0};
  write_finished_cell(root, planner);
  write_tracking(root, planner);
  const fs::path out = dir.file("report");
  figures_section(root, out, read_suite_results(root.string()));
  const std::string script = read_file((out / "figures" / "data" / "tracking_env2.svg.gp").string());
  EXPECT_NE(script.find("cells/ompl-sst/env2/seed-0/eval/tracking.csv"), std::string::npos) << script;
  EXPECT_NE(script.find("title 'Tracking errors of the hexarotor, env2 (lowest seed of each method; position errors under "
                        "1e-7 m drawn at 1e-7)'\n"),
            std::string::npos)
      << script;
}

}  // namespace
}  // namespace uavbench::report
