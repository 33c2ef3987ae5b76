// Every record of a cell's files reads a committed cell's real file and
// writes it back byte for byte: the structs are the contract the suites,
// the report and the committed results share.
#include "uavbench/core/cell_files.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

const std::string kCells = std::string(UAVBENCH_SOURCE_DIR) + "/results/paper/cells/";
const std::string kLearnerCell = kCells + "sacher/env1/seed-1/";
const std::string kPlannerCell = kCells + "ompl-kpiece1/env2a/seed-3/";

// Reads `file` into T and writes T back.
template <typename T>
std::string round_trip(const std::string& file) {
  const T record = nlohmann::json::parse(read_file(file)).get<T>();
  return cell_file_text(nlohmann::json(record));
}

TEST(CellFilesTest, CellRecordOfALearnerWritesBackIdentically) {
  EXPECT_EQ(round_trip<CellRecord>(kLearnerCell + "cell.json"), read_file(kLearnerCell + "cell.json"));
  EXPECT_EQ(round_trip<CellConfig>(kLearnerCell + "config.json"), read_file(kLearnerCell + "config.json"));
}

TEST(CellFilesTest, CellRecordAndConfigOfAPlannerWriteBackIdentically) {
  EXPECT_EQ(round_trip<CellRecord>(kPlannerCell + "cell.json"), read_file(kPlannerCell + "cell.json"));
  EXPECT_EQ(round_trip<CellConfig>(kPlannerCell + "config.json"), read_file(kPlannerCell + "config.json"));
}

TEST(CellFilesTest, TrainRunRecordWritesBackIdentically) {
  const std::string file = kLearnerCell + "train/run.json";
  EXPECT_EQ(round_trip<TrainRunRecord>(file), read_file(file));
}

TEST(CellFilesTest, PlanRunRecordWritesBackIdentically) {
  const std::string file = kPlannerCell + "plan/run.json";
  EXPECT_EQ(round_trip<PlanRunRecord>(file), read_file(file));
}

TEST(CellFilesTest, EvalSummariesWriteBackIdentically) {
  for (const std::string& cell : {kLearnerCell, kPlannerCell}) {
    const std::string file = cell + "eval/summary.json";
    EXPECT_EQ(round_trip<EvalSummary>(file), read_file(file)) << file;
  }
}

TEST(CellFilesTest, InfiniteClearanceIsNullAndReadsBackAsInfinity) {
  EvalSummary summary;
  summary.min_clearance = std::numeric_limits<double>::infinity();
  const std::string text = nlohmann::json(summary).dump();
  EXPECT_NE(text.find("\"min_clearance\":null"), std::string::npos);
  EXPECT_TRUE(std::isinf(nlohmann::json::parse(text).get<EvalSummary>().min_clearance));
}

TEST(CellFilesTest, AFieldAnOlderSummaryLacksIsNotMeasured) {
  const EvalSummary summary = nlohmann::json::parse(R"({"return": -3.5, "success": true})").get<EvalSummary>();
  EXPECT_EQ(summary.total_return, -3.5);
  EXPECT_TRUE(summary.success);
  EXPECT_TRUE(std::isnan(summary.track_max_yaw));
  EXPECT_TRUE(std::isnan(summary.track_saturated_fraction));
}

TEST(CellFilesTest, AnOlderCellWithoutSceneRefOrConfigReadsWithDefaults) {
  const CellRecord cell = nlohmann::json::parse(R"({"kind": "planner", "scene": "env2", "seed": 4})").get<CellRecord>();
  EXPECT_EQ(cell.scene_ref, "env2");
  EXPECT_EQ(cell.seed, 4u);
  EXPECT_FALSE(cell.config.has_value());
  EXPECT_FALSE(cell.resumed_training);
}

TEST(CellFilesTest, ARunRecordWithoutProgressIsRefused) {
  EXPECT_THROW(nlohmann::json::parse(R"({"episodes": 10})").get<TrainRunRecord>(), nlohmann::json::exception);
}

}  // namespace
}  // namespace uavbench
