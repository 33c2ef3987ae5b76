// Where each file of a cell lives and which columns its CSV files have, as
// core/cell_files.hpp declares them: the suite's paths and the commands'
// --out names must agree, and the headers must be the committed cells'.
#include "uavbench/core/cell_files.hpp"

#include <string>

#include <gtest/gtest.h>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

const std::string kResults = std::string(UAVBENCH_SOURCE_DIR) + "/results/";

// The first line of a committed file.
std::string header_of(const std::string& file) {
  const std::string text = read_file(file);
  return text.substr(0, text.find('\n'));
}

TEST(CellLayoutTest, AStepFileLivesInItsStepsFolderUnderTheNameItsCommandWrites) {
  EXPECT_EQ(kTrainCurveFile.in_cell("cells/sac/env1/seed-1"), "cells/sac/env1/seed-1/train/curve.csv");
  EXPECT_EQ(kTrainCurveFile.in_out("run"), "run/curve.csv");
  EXPECT_EQ(kEvalSummaryFile.in_cell_text(), "eval/summary.json");
  EXPECT_EQ(kCellRecordFile.in_cell("cells/sac/env1/seed-1"), "cells/sac/env1/seed-1/cell.json");
  EXPECT_EQ(final_path_file(true).in_cell_text(), "train/path.csv");
  EXPECT_EQ(final_path_file(false).in_cell_text(), "plan/path.csv");
}

TEST(CellLayoutTest, EveryDeclaredFileOfACommittedLearnerAndPlannerCellIsThere) {
  const std::string learner = kResults + "paper/cells/sacher/env2/seed-1";
  for (const CellFile& f : {kCellConfigFile, kCellRecordFile, kTrainRunFile, kTrainCurveFile, kTrainEvalsFile,
                            kTrainPathFile, kEvalSummaryFile, kEvalTrackingFile}) {
    EXPECT_TRUE(std::filesystem::exists(f.in_cell(learner))) << f.in_cell_text();
  }
  const std::string planner = kResults + "paper/cells/ompl-sst/env2/seed-1";
  for (const CellFile& f : {kPlanRunFile, kPlanPathFile, kEvalSummaryFile}) {
    EXPECT_TRUE(std::filesystem::exists(f.in_cell(planner))) << f.in_cell_text();
  }
}

TEST(CellLayoutTest, HeadersAreTheOnesTheCommittedCellsHave) {
  const std::string uav = kResults + "paper/cells/sacher/env2/seed-1/";
  EXPECT_EQ(header_of(kTrainCurveFile.in_cell(uav)), CurveColumns::header(false));
  EXPECT_EQ(header_of(kTrainPathFile.in_cell(uav)), PathColumns::header());
  // A cell with demonstrations (random_start) and of a trainer that records collisions in its evaluations.
  const std::string explores = kResults + "obstacles/cells/sacher+ompl-rrt/env2/seed-1/";
  EXPECT_EQ(header_of(kTrainCurveFile.in_cell(explores)), CurveColumns::header(true));
  EXPECT_EQ(header_of(kTrainEvalsFile.in_cell(explores)), EvalsColumns::header());
  const std::string hopper = kResults + "mujoco/cells/sac/mujoco-hopper/seed-1/";
  EXPECT_EQ(header_of(kTrainCurveFile.in_cell(hopper)), LocomotionCurveColumns::header(false));
  EXPECT_EQ(header_of(kTrainEvalsFile.in_cell(hopper)), LocomotionEvalsColumns::header(false));
  const std::string velocity = kResults + "mujoco/cells/sacher/mujoco-ant-velocity/seed-1/";
  EXPECT_EQ(header_of(kTrainCurveFile.in_cell(velocity)), LocomotionCurveColumns::header(true));
  EXPECT_EQ(header_of(kTrainEvalsFile.in_cell(velocity)), LocomotionEvalsColumns::header(true));
}

TEST(CellLayoutTest, TheTrackingColumnsTheFiguresReadAreInACommittedTrackingFile) {
  const CsvTable tracking = CsvTable::read(kEvalTrackingFile.in_cell(kResults + "paper/cells/sacher/env2/seed-1").string());
  for (const char* column : {TrackingColumns::kT, TrackingColumns::kPosError, TrackingColumns::kYawError}) {
    EXPECT_TRUE(tracking.has_column(column)) << column;
  }
}

TEST(CellLayoutTest, AFileThatIsNotJsonIsOneErrorNamingIt) {
  const std::string file = kResults + "paper/cells/sacher/env2/seed-1/train/curve.csv";
  try {
    read_cell_record<TrainRunRecord>(file);
    FAIL() << "read a CSV file as a run record";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file + ": not valid JSON", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace uavbench
