// The training scene's margins and bonus (docs/learners.md, "Landing
// margin", "Obstacle margin", "Landing bonus"): training towards a smaller
// square among wider cylinders, paid another landing reward, scoring in the
// scene's own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/training/trainer.hpp"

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

TEST(ObstacleMarginTest, TheTrainingSceneWidensOnlyItsCylinders) {
  const Scene scene = load_scene("env2");
  EXPECT_EQ(training_scene(scene, 0.0, 0.0), scene);
  Scene expected = scene;
  for (Cylinder& c : expected.obstacles) c.radius += 0.05;
  EXPECT_EQ(training_scene(scene, 0.0, 0.05), expected);
  expected.landing.lx -= 0.1;
  expected.landing.ly -= 0.1;
  EXPECT_EQ(training_scene(scene, 0.1, 0.05), expected);
  // env2's start is 7.07 m from the nearest centre: cylinders 7 m wider
  // would cover it, so each grows only to a micrometre short of the start
  // (less the body radius) or the landing square, whichever is nearer.
  const Scene wide = training_scene(scene, 0.0, 7.0);
  for (std::size_t i = 0; i < wide.obstacles.size(); ++i) {
    const Cylinder& c = scene.obstacles[i];
    EXPECT_NEAR(wide.obstacles[i].radius, std::min(c.radius + 7.0, cylinder_room(scene, c) - 1e-6), 1e-12);
    EXPECT_LT(wide.obstacles[i].radius, cylinder_room(scene, c));
  }
  EXPECT_LT(wide.obstacles[0].radius, scene.obstacles[0].radius + 7.0);
}

TEST(ObstacleMarginTest, BesideARandomisedGoalRegionACylinderGrowsOnlyAsFarAsTheChecksAllow) {
  // env2-random's goals lie in [-2, 4]^2 with squares of half-width 0.2:
  // the cylinder at (5, 5) of radius 1 is hypot(0.8, 0.8) = 1.1314 m from
  // the nearest square, the body radius is 0.1, so it may grow to 1.0314 m;
  // the other eight are far enough from every square and start for 0.15 m.
  const Scene scene = load_scene("env2-random");
  const Scene training = training_scene(scene, 0.0, 0.15);
  ASSERT_EQ(training.obstacles.size(), 9U);
  for (std::size_t i = 0; i < training.obstacles.size(); ++i) {
    const Cylinder& c = scene.obstacles[i];
    if (c.x == 5.0 && c.y == 5.0) {
      EXPECT_NEAR(training.obstacles[i].radius, std::hypot(0.8, 0.8) - 0.1 - 1e-6, 1e-9);
    } else {
      EXPECT_EQ(training.obstacles[i].radius, c.radius + 0.15) << "cylinder " << i;
    }
  }
  EXPECT_NO_THROW(validate_scene(training, "test"));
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

TEST(ObstacleMarginTest, CollisionsAreTheScenesOwnAndRewardsTheWiderCylinders) {
  // Every episode flies warm-up torques from the same generator, so the
  // runs with and without the margin fly the same states: they must record
  // the same collisions. The start heads down the diagonal, which passes
  // the cylinder 1.41 m from its centre: clear of it (1 m + the body's
  // 0.1 m), inside it 1.5 m wider, where its penalty band is.
  TempDir dir;
  const std::string scene = dir.write("offset.yaml", R"(name: offset
bounds: {x: [-5, 25], y: [-5, 25], z: [0, 10]}
start: {x: 20, y: 20, z: 10, psi: 3.9269908169872414, psi_dot: 0}
goal: {x: 0, y: 0}
landing: {lx: 0.2, ly: 0.2}
kinematics: {v1: 2, v2: 0.5, dt: 0.1, tau: [-0.5, 0.5]}
reward: {k1: 0.001, k2: 1e-04, c1: 10, c2: 10, c3: 0.2}
obstacles:
  - {x: 15, y: 13, radius: 1}
body_radius: 0.1
)");
  auto run = [&](const std::string& name, const SettingList& extra) {
    TrainRequest r = tiny_run(dir.file(name), extra);
    r.scene = scene;
    r.episodes = 6;
    r.settings.push_back({"warmup_steps", "2000"});
    EXPECT_EQ(train(r).status, TrainStatus::kComplete);
    return CsvTable::read(dir.file(name + "/curve.csv"));
  };
  const CsvTable plain = run("plain", {});
  const CsvTable margin = run("margin", {{"obstacle_margin", "1.5"}});
  ASSERT_EQ(plain.rows(), 6u);
  ASSERT_EQ(margin.rows(), 6u);
  bool band_only = false;  // penalised among the wider cylinders, clear of the real ones
  for (std::size_t row = 0; row < plain.rows(); ++row) {
    EXPECT_EQ(margin.number(row, "steps"), plain.number(row, "steps"));
    EXPECT_EQ(margin.number(row, "collided"), plain.number(row, "collided")) << "episode " << row + 1;
    band_only = band_only ||
                (plain.number(row, "collided") == 0.0 && margin.number(row, "return") < plain.number(row, "return") - 1.0);
  }
  EXPECT_TRUE(band_only) << "no flight passed the wider cylinder without touching the real one: nothing is checked";
  const auto recorded = nlohmann::json::parse(read_file(dir.file("margin/run.json")));
  EXPECT_EQ(recorded["config"]["obstacle_margin"], "1.5");
  EXPECT_FALSE(nlohmann::json::parse(read_file(dir.file("plain/run.json")))["config"].contains("obstacle_margin"));
}

TEST(LandingBonusTest, OnlyTheLearnersRewardChangesNotTheGeometryThePlannersSee) {
  const Scene scene = load_scene("env2");
  TrainerConfig config;
  config.obstacle_margin = 0.05;
  config.landing_bonus = 30.0;
  Scene expected = training_scene(scene, config);
  EXPECT_EQ(expected.reward.c1, scene.reward.c1);  // demonstrations are planned on this one
  expected.reward.c1 = 30.0;
  EXPECT_EQ(learner_scene(scene, config), expected);
  EXPECT_TRUE(trains_on_another_scene(config));
  EXPECT_EQ(learner_scene(scene, TrainerConfig{}), scene);
  EXPECT_FALSE(trains_on_another_scene(TrainerConfig{}));
}

// Warm-up torques come from the same generator whatever the learner is paid,
// so runs that differ only in the learner's reward fly the same episodes.
CsvTable fly_warmup_episodes(const TempDir& dir, const std::string& name, const SettingList& extra) {
  TrainRequest r = tiny_run(dir.file(name), extra);
  r.episodes = 40;
  r.settings.push_back({"warmup_steps", "100000"});
  r.settings.push_back({"exploring_starts", "1"});  // random starts all over the scene, so that some flights cross the square
  EXPECT_EQ(train(r).status, TrainStatus::kComplete);
  return CsvTable::read(dir.file(name + "/curve.csv"));
}

// The setting is recorded, and the final path is scored in the scene itself.
void expect_recorded_and_scored_in_the_scene(const TempDir& dir, const std::string& name, const std::string& key,
                                             const std::string& value) {
  const auto recorded = nlohmann::json::parse(read_file(dir.file(name + "/run.json")));
  EXPECT_EQ(recorded["config"][key], value);
  EXPECT_FALSE(nlohmann::json::parse(read_file(dir.file("plain/run.json")))["config"].contains(key));
  const Flight flight = replay(load_scene("env1"), read_path_csv(dir.file(name + "/path.csv")));
  EXPECT_NEAR(flight.total_return, recorded["results"]["final_return"].get<double>(), 1e-9);
}

TEST(LandingBonusTest, TheCurvePaysTheBonusAndTheFinalPathIsScoredInTheScene) {
  // A landing's return differs by exactly the bonus's difference, any other
  // episode's not at all.
  TempDir dir;
  const CsvTable plain = fly_warmup_episodes(dir, "plain", {});
  const CsvTable bonus = fly_warmup_episodes(dir, "bonus", {{"landing_bonus", "25"}});
  ASSERT_EQ(plain.rows(), bonus.rows());
  int landings = 0;
  for (std::size_t row = 0; row < plain.rows(); ++row) {
    ASSERT_EQ(bonus.number(row, "steps"), plain.number(row, "steps"));
    ASSERT_EQ(bonus.number(row, "success"), plain.number(row, "success"));
    const double paid = plain.number(row, "success") == 1.0 ? 25.0 - load_scene("env1").reward.c1 : 0.0;
    EXPECT_NEAR(bonus.number(row, "return") - plain.number(row, "return"), paid, 1e-9) << "episode " << row + 1;
    landings += static_cast<int>(plain.number(row, "success"));
  }
  EXPECT_GT(landings, 0) << "no episode landed: the bonus is not checked";
  expect_recorded_and_scored_in_the_scene(dir, "bonus", "landing_bonus", "25");
}

TEST(LandingCentringTest, OnlyTheLearnersRewardChanges) {
  const Scene scene = load_scene("env2");
  TrainerConfig config;
  config.landing_centring = 10.0;
  EXPECT_EQ(training_scene(scene, config), scene);  // demonstrations are planned on this one
  Scene expected = scene;
  expected.reward.centring = 10.0;
  EXPECT_EQ(learner_scene(scene, config), expected);
  EXPECT_TRUE(trains_on_another_scene(config));
}

TEST(LandingCentringTest, TheCurvePaysAShareOfItOnLandingsAndTheFinalPathIsScoredInTheScene) {
  // Each landing is paid between 0 and the whole centring pay more, by how
  // near its line of flight passes the goal; any other episode nothing.
  TempDir dir;
  const CsvTable plain = fly_warmup_episodes(dir, "plain", {});
  const CsvTable centred = fly_warmup_episodes(dir, "centred", {{"landing_centring", "25"}});
  ASSERT_EQ(plain.rows(), centred.rows());
  int landings = 0;
  int paid_between = 0;  // landings paid strictly more than nothing and less than all of it
  for (std::size_t row = 0; row < plain.rows(); ++row) {
    ASSERT_EQ(centred.number(row, "steps"), plain.number(row, "steps"));
    const double paid = centred.number(row, "return") - plain.number(row, "return");
    if (plain.number(row, "success") == 1.0) {
      ++landings;
      EXPECT_GE(paid, 0.0) << "episode " << row + 1;
      EXPECT_LE(paid, 25.0) << "episode " << row + 1;
      paid_between += paid > 1e-6 && paid < 25.0 - 1e-6;
    } else {
      EXPECT_EQ(paid, 0.0) << "episode " << row + 1;
    }
  }
  EXPECT_GT(paid_between, 0) << landings << " landings, none paid part of the centring: the share is not checked";
  expect_recorded_and_scored_in_the_scene(dir, "centred", "landing_centring", "25");
}

TEST(UnrecordedDefaultTest, OursOffIsLeftOutOfTheRecordAndOnIsKept) {
  EXPECT_TRUE(is_unrecorded_default("landing_bonus", "0"));
  EXPECT_FALSE(is_unrecorded_default("landing_bonus", "30"));
  EXPECT_TRUE(is_unrecorded_default("explore_with_average", "false"));
  EXPECT_FALSE(is_unrecorded_default("explore_with_average", "true"));  // strtod reads "true" as 0
  EXPECT_TRUE(is_unrecorded_default("landing_centring", "0"));
  EXPECT_FALSE(is_unrecorded_default("tau", "0"));  // the paper's settings are always recorded
}

TEST(LandingMarginTest, AMarginThatLeavesNoSquareIsRefusedBeforeAnyWork) {
  TempDir dir;
  EXPECT_THROW(train(tiny_run(dir.file("run"), {{"landing_margin", "0.2"}})), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("run")));
}

}  // namespace
}  // namespace uavbench::rl
