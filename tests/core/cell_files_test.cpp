// Every record of a cell's files reads a committed cell's real file and
// writes it back byte for byte (but for the keys renamed to the outputs'
// one vocabulary): the structs are the contract the suites, the report and
// the committed results share.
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

// A learner's fallback reads back; a cell without one has no key (and so
// the committed cells keep their config.json).
TEST(CellFilesTest, ALearnersFallbackReadsBackAndIsAbsentWithoutOne) {
  CellConfig config;
  config.name = "sacher";
  config.episodes = 10;
  config.fallback = "ompl-sst:2+nlopt-slsqp:3";
  const nlohmann::json j = config;
  EXPECT_EQ(j.at("fallback"), "ompl-sst:2+nlopt-slsqp:3");
  EXPECT_EQ(j.get<CellConfig>(), config);
  config.fallback.clear();
  EXPECT_FALSE(nlohmann::json(config).contains("fallback"));
  EXPECT_EQ(nlohmann::json(config).get<CellConfig>(), config);
}

TEST(CellFilesTest, TrainRunRecordWritesBackIdentically) {
  const std::string file = kLearnerCell + "train/run.json";
  EXPECT_EQ(round_trip<TrainRunRecord>(file), read_file(file));
}

// What a committed file written with `success` becomes when written again:
// `landed` in its place and `clean` beside it, every other key as it was.
nlohmann::json in_one_vocabulary(nlohmann::json j) {
  const bool landed = j.at("success").get<bool>();
  j.erase("success");
  j["landed"] = landed;
  j["clean"] = landed && !j.at("collided").get<bool>();
  return j;
}

TEST(CellFilesTest, PlanRunRecordWritesBackInTheOneVocabulary) {
  const std::string file = kPlannerCell + "plan/run.json";
  nlohmann::json expected = nlohmann::json::parse(read_file(file));
  ASSERT_TRUE(expected.at("replay").contains("success")) << "the committed cell is of the older vocabulary";
  expected["replay"] = in_one_vocabulary(expected["replay"]);
  EXPECT_EQ(round_trip<PlanRunRecord>(file), cell_file_text(expected));
}

TEST(CellFilesTest, EvalSummariesWriteBackInTheOneVocabulary) {
  for (const std::string& cell : {kLearnerCell, kPlannerCell}) {
    const std::string file = cell + "eval/summary.json";
    EXPECT_EQ(round_trip<EvalSummary>(file), cell_file_text(in_one_vocabulary(nlohmann::json::parse(read_file(file)))))
        << file;
  }
}

TEST(CellFilesTest, ALandingThroughAnObstacleIsLandedButNotClean) {
  EvalSummary summary;
  summary.landed = true;
  summary.collided = true;
  const nlohmann::json j = summary;
  EXPECT_EQ(j["landed"], true);
  EXPECT_EQ(j["clean"], false);
  EXPECT_FALSE(j.contains("success"));
  EXPECT_TRUE(j.get<EvalSummary>().landed);
}

TEST(CellFilesTest, AnOlderSummaryOfSampledEpisodesReadsItsRatesUnderTheNewNames) {
  // Two episodes, one landed clean, one landed through an obstacle.
  const EvalSummary summary = nlohmann::json::parse(R"({"success": true, "collided": false, "success_rate": 1.0,
      "episodes": [{"seed": 1, "return": -1, "success": true, "collided": false, "steps": 9},
                   {"seed": 2, "return": -9, "success": true, "collided": true, "steps": 12}]})")
                                  .get<EvalSummary>();
  ASSERT_EQ(summary.episodes.size(), 2u);
  EXPECT_TRUE(summary.episodes[1].landed);
  EXPECT_FALSE(summary.episodes[1].clean());
  EXPECT_EQ(summary.landed_rate, 1.0);
  EXPECT_EQ(summary.clean_rate, 0.5);  // not in the file: counted from its episodes
}

TEST(CellFilesTest, AMujocoEvaluationIsAnEvalSummaryWithALocomotionBlock) {
  // A committed MuJoCo evaluation, written before the block: its keys at the top level.
  const std::string file = std::string(UAVBENCH_SOURCE_DIR) + "/results/mujoco/evaluations/sac-ant-best/summary.json";
  const nlohmann::json flat = nlohmann::json::parse(read_file(file));
  const EvalSummary summary = flat.get<EvalSummary>();
  ASSERT_TRUE(summary.locomotion.has_value());
  EXPECT_EQ(summary.scene, "mujoco:ant");
  EXPECT_EQ(summary.locomotion->agent, "sac");
  EXPECT_EQ(summary.locomotion->episodes, flat["episodes"].get<int>());
  EXPECT_EQ(summary.locomotion->mean_return, flat["mean_return"].get<double>());
  EXPECT_EQ(summary.locomotion->terminated_episodes, flat["terminated_episodes"].get<int>());
  EXPECT_FALSE(summary.locomotion->velocity_error.has_value());
  // Written again: scene and source, and the rest in the block, which reads back the same.
  const nlohmann::json written = summary;
  EXPECT_EQ(written.size(), 3u);
  EXPECT_FALSE(written.contains("landed"));  // no path: nothing landed or not
  nlohmann::json expected = flat;
  expected.erase("scene");
  expected.erase("source");
  EXPECT_EQ(written["locomotion"], expected);
  EXPECT_EQ(nlohmann::json(written.get<EvalSummary>()), written);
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
  EXPECT_TRUE(summary.landed);  // "success" in older files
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
