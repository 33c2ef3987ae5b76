// Learners with demonstrations in a suite (docs/learners.md, "Demonstrations").
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/suite/cell_steps.hpp"
#include "uavbench/eval/suite/demonstration_source.hpp"
#include "uavbench/eval/suite/suite_file.hpp"
#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench {
namespace {

using testing::TempDir;

TEST(SuiteDemonstrationsTest, ALearnerEntryTakesDemonstrationsAndItsLabelSaysWhatItLearnedFrom) {
  TempDir dir;
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", R"(name: t
scenes: [env2]
seeds: [1]
learners:
  - {agent: sacher, episodes: 10, demonstrations: [planner:nlopt-slsqp, demo.csv]}
  - {agent: sacher, episodes: 10, demonstrations: [planner:ompl-rrt:2], label: taught}
  - {agent: sacher, episodes: 10}
)"));
  ASSERT_EQ(spec.methods.size(), 3u);
  EXPECT_EQ(spec.methods[0].label, "sacher+nlopt-slsqp+demo");
  ASSERT_EQ(spec.methods[0].demonstrations.size(), 2u);
  EXPECT_EQ(spec.methods[0].demonstrations[0], "planner:nlopt-slsqp");
  EXPECT_EQ(spec.methods[0].demonstrations[1], dir.file("demo.csv"));  // beside the suite file
  EXPECT_EQ(spec.methods[1].label, "taught");
  EXPECT_EQ(spec.methods[2].label, "sacher");
  EXPECT_TRUE(spec.methods[2].demonstrations.empty());
}

TEST(SuiteDemonstrationsTest, BadDemonstrationsAreRefusedWithTheField) {
  TempDir dir;
  for (const char* demos : {"[planner:nope]", "[planner:]", "planner:nlopt-slsqp", "[planner:nlopt-slsqp:no_such=1]",
                            "[planner:nlopt-slsqp:clearance_margin=-1]"}) {
    const std::string file = dir.write("suite.yaml", std::string("name: t\nscenes: [env2]\nseeds: [1]\nlearners:\n"
                                                                 "  - {agent: sacher, episodes: 1, demonstrations: ") +
                                                         demos + "}\n");
    try {
      load_suite(file);
      ADD_FAILURE() << demos << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("learners[0].demonstrations"), std::string::npos) << e.what();
    }
  }
}

TEST(SuiteDemonstrationsTest, APlannersSettingsShapeItsDemonstrationAndAreRecorded) {
  const Scene scene = load_scene("env2");
  const rl::DemonstrationInput grazing = make_demonstration("planner:nlopt-slsqp:4", scene, 1);
  const rl::DemonstrationInput wide = make_demonstration("planner:nlopt-slsqp:4:clearance_margin=0.2", scene, 1);
  EXPECT_EQ(wide.record.planner_settings.at("clearance_margin"), "0.2");
  EXPECT_NE(grazing.record.planner_settings.at("clearance_margin"), "0.2");
  // NLopt's default keeps 2 mm from the cylinders; asked for 20 cm, it keeps them.
  const CollisionWorld world(scene);
  const auto min_clearance = [&](const Path& path) {
    double least = 1e9;
    for (const PathSample& sample : path.samples) least = std::min(least, world.clearance(sample.state));
    return least;
  };
  EXPECT_LT(min_clearance(grazing.path), 0.05);
  EXPECT_GE(min_clearance(wide.path), 0.2 - 1e-3);
  try {
    make_demonstration("planner:nlopt-slsqp:4:no_such=1", scene, 1);
    ADD_FAILURE() << "an unknown planner setting was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such"), std::string::npos) << e.what();
  }
}

TEST(SuiteDemonstrationsTest, TheTrainStepPassesThemOnAndTheConfigRecordsThem) {
  TrainStep train{"sacher", "env2", 10, 1, false, {"batch_size=32"}, {"planner:nlopt-slsqp"}, 0};
  const std::vector<std::string> argv = step_argv("uavbench", {"train", train, "train/path.csv"});
  const auto at = std::find(argv.begin(), argv.end(), "--demonstrations");
  ASSERT_NE(at, argv.end());
  EXPECT_EQ(*(at + 1), "planner:nlopt-slsqp");
  // A resumed run keeps those it started with.
  train.resume = true;
  const std::vector<std::string> resumed = step_argv("uavbench", {"train", train, "train/path.csv"});
  EXPECT_EQ(std::find(resumed.begin(), resumed.end(), "--demonstrations"), resumed.end());
  // config.json: the demonstrations, absent without.
  CellConfig config{"sacher", {}, 10, std::nullopt, {"planner:nlopt-slsqp"}, std::nullopt, std::nullopt, ""};
  const nlohmann::json j = config;
  EXPECT_EQ(j.at("demonstrations").get<std::vector<std::string>>(), config.demonstrations);
  EXPECT_EQ(j.get<CellConfig>(), config);
  EXPECT_FALSE(nlohmann::json(CellConfig{"sacher", {}, 10, std::nullopt, {}, std::nullopt, std::nullopt, ""}).contains("demonstrations"));
}

TEST(SuiteDemonstrationsTest, ALearnersComputeTimeIncludesItsPlannersTime) {
  // 100 s of training, taught by a planner that took 10 s and by a file.
  TempDir dir;
  const std::filesystem::path train = dir.path() / "cells" / "sacher+nlopt-slsqp" / "env2" / "seed-1" / "train";
  std::filesystem::create_directories(train);
  write_file_atomically((train.parent_path() / "cell.json").string(),
                        R"({"method": "sacher+nlopt-slsqp", "kind": "learner", "scene": "env2", "seed": 1})");
  write_file_atomically((train / "curve.csv").string(),
                        "episode,steps,return,success,collided,wall_s\n1,200,-130,0,0,100\n");
  TrainRunRecord run;
  run.episodes = run.episodes_done = 1;
  run.timings.wall_s = 100.0;
  DemonstrationRecord planned;
  planned.source = "planner:nlopt-slsqp";
  planned.planner = "nlopt-slsqp";
  planned.planning_time_s = 10.0;
  DemonstrationRecord file;
  file.source = "demo.csv";
  run.demonstrations = {planned, file};
  write_file_atomically((train / "run.json").string(), nlohmann::json(run).dump());
  const std::vector<CellResult> results = read_suite_results(dir.path().string());
  ASSERT_EQ(results.size(), 1u);
  EXPECT_DOUBLE_EQ(results[0].demonstration_planning_s, 10.0);
  EXPECT_DOUBLE_EQ(results[0].compute_time_s(), 110.0);
}

}  // namespace
}  // namespace uavbench
