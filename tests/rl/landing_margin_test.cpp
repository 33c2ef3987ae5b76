// The landing margin (docs/learners.md, "Landing margin"): training towards
// a smaller square, scoring in the scene's own.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/trainer.hpp"

namespace uavbench::rl {
namespace {

using testing::TempDir;

TEST(LandingMarginTest, TheTrainingSceneDiffersOnlyInItsLandingSquare) {
  const Scene scene = load_scene("env2");
  EXPECT_EQ(training_scene(scene, 0.0), scene);
  Scene expected = scene;
  expected.landing.lx = scene.landing.lx - 0.05;
  expected.landing.ly = scene.landing.ly - 0.05;
  EXPECT_EQ(training_scene(scene, 0.05), expected);
  EXPECT_THROW(training_scene(scene, scene.landing.lx), InputError);
}

TrainRequest tiny_run(const std::string& out, const SettingList& extra) {
  TrainRequest r;
  r.agent = "sacher";
  r.scene = "env1";
  r.episodes = 3;
  r.seed = 4;
  r.seed_given = true;
  r.out_dir = out;
  r.quiet = true;
  r.settings = {{"hidden_units", "16"}, {"batch_size", "32"}, {"warmup_steps", "100"}, {"eval_every", "1"}};
  r.settings.insert(r.settings.end(), extra.begin(), extra.end());
  return r;
}

TEST(LandingMarginTest, ARunRecordsItsMarginAndScoresItsFinalPathInTheScene) {
  TempDir dir;
  ASSERT_EQ(train(tiny_run(dir.file("margin"), {{"landing_margin", "0.1"}})).status, TrainStatus::kComplete);
  ASSERT_EQ(train(tiny_run(dir.file("plain"), {})).status, TrainStatus::kComplete);
  const auto margin = nlohmann::json::parse(read_file(dir.file("margin/run.json")));
  const auto plain = nlohmann::json::parse(read_file(dir.file("plain/run.json")));
  EXPECT_EQ(margin["config"]["landing_margin"], "0.1");
  EXPECT_FALSE(plain["config"].contains("landing_margin"));  // a run without it is what it always was
  // The final path's numbers are the scene's own, not the smaller square's.
  const Flight flight = replay(load_scene("env1"), read_path_csv(dir.file("margin/path.csv")));
  EXPECT_NEAR(flight.total_return, margin["results"]["final_return"].get<double>(), 1e-9);
  EXPECT_EQ(flight.success, margin["results"]["final_success"].get<bool>());
}

TEST(LandingMarginTest, AMarginThatLeavesNoSquareIsRefusedBeforeAnyWork) {
  TempDir dir;
  EXPECT_THROW(train(tiny_run(dir.file("run"), {{"landing_margin", "0.2"}})), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("run")));
}

}  // namespace
}  // namespace uavbench::rl
