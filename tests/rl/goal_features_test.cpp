// Goal features (docs/learners.md, "Goal features"): two inputs that give
// the position relative to the goal at the resolution of the landing square.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/training/observation_normalizer.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {
namespace {

using testing::TempDir;

TEST(GoalFeaturesTest, TwoInputsFollowThePapersSevenOnlyWhenAsked) {
  const Scene scene = load_scene("env2");
  const ObservationNormalizer paper = ObservationNormalizer::for_scene(scene);
  const ObservationNormalizer features = ObservationNormalizer::for_scene(scene, 0.5);
  EXPECT_EQ(paper.size(), 7);
  EXPECT_EQ(features.size(), 9);
  // 5 cm beside the square's corner (0.25, -0.25) against its centre: in the
  // paper's seven inputs the two states differ by 0.003-0.017; here by 0.2.
  const UavState beside{0.25, -0.25, 2.85, 3.6, 0.0};
  const Goal goal{0.0, 0.0};
  float a[ObservationNormalizer::kMaxSize] = {};
  float b[ObservationNormalizer::kMaxSize] = {};
  paper.apply(make_observation(beside, goal), a);
  features.apply(make_observation(beside, goal), b);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(a[i], b[i]) << i;  // the seven are untouched
  EXPECT_FLOAT_EQ(b[7], std::tanh(0.25f / 0.5f));
  EXPECT_FLOAT_EQ(b[8], std::tanh(-0.25f / 0.5f));
  // They follow the goal, so a relabelled goal moves them.
  features.apply(make_observation(beside, Goal{0.25, -0.25}), b);
  EXPECT_FLOAT_EQ(b[7], 0.0f);
  EXPECT_FLOAT_EQ(b[8], 0.0f);
}

TEST(GoalFeaturesTest, TheScaleIsSavedAndAFormat2FileReadsAsWithout) {
  const ObservationNormalizer features = ObservationNormalizer::for_scene(load_scene("env2"), 0.5);
  BinaryWriter out;
  features.save(out);
  BinaryReader in(out.bytes(), "test");
  ObservationNormalizer loaded;
  loaded.load(in);
  EXPECT_EQ(loaded, features);
  // Format 2 stored the offsets and scales only.
  BinaryWriter old;
  old.write_floats(features.offset.data(), features.offset.size());
  old.write_floats(features.scale.data(), features.scale.size());
  BinaryReader old_in(old.bytes(), "old");
  old_in.set_format_version(2);
  loaded.goal_feature_scale = 7.0f;
  loaded.load(old_in);
  EXPECT_EQ(loaded.goal_feature_scale, 0.0f);
  EXPECT_EQ(loaded.size(), 7);
  EXPECT_EQ(old_in.remaining(), 0u);
}

TrainRequest tiny_run(const std::string& out, const SettingList& extra, int episodes = 3) {
  TrainRequest r;
  r.agent = "sacher";
  r.scene = "env2";
  r.episodes = episodes;
  r.seed = 5;
  r.seed_given = true;
  r.out_dir = out;
  r.quiet = true;
  r.settings = {{"hidden_units", "16"}, {"batch_size", "32"}, {"warmup_steps", "100"}, {"eval_every", "1"},
                {"checkpoint_every", "2"}};
  r.settings.insert(r.settings.end(), extra.begin(), extra.end());
  return r;
}

TEST(GoalFeaturesTest, APolicyWithThemHasNineInputsFliesAndSaysSo) {
  TempDir dir;
  ASSERT_EQ(train(tiny_run(dir.file("gf"), {{"goal_features", "0.5"}})).status, TrainStatus::kComplete);
  ASSERT_EQ(train(tiny_run(dir.file("plain"), {})).status, TrainStatus::kComplete);
  const LoadedPolicy gf = load_policy_file(dir.file("gf/policy.bin"));
  EXPECT_EQ(gf.info.context.observation_size, 9);
  EXPECT_EQ(gf.info.normalizer.goal_feature_scale, 0.5f);
  EXPECT_NO_THROW(check_uav_policy(gf, "gf/policy.bin"));
  EXPECT_EQ(load_policy_file(dir.file("plain/policy.bin")).info.context.observation_size, 7);
  const auto gf_run = nlohmann::json::parse(read_file(dir.file("gf/run.json")));
  const auto plain_run = nlohmann::json::parse(read_file(dir.file("plain/run.json")));
  EXPECT_EQ(gf_run["config"]["goal_features"], "0.5");
  EXPECT_FALSE(plain_run["config"].contains("goal_features"));  // a run without them is what it always was
  // Different inputs, different learning: the same seed flies another path.
  EXPECT_NE(read_file(dir.file("gf/path.csv")), read_file(dir.file("plain/path.csv")));
}

TEST(GoalFeaturesTest, ResumeWithThemContinuesExactly) {
  TempDir dir;
  ASSERT_EQ(train(tiny_run(dir.file("whole"), {{"goal_features", "0.5"}}, 4)).status, TrainStatus::kComplete);
  ASSERT_EQ(train(tiny_run(dir.file("split"), {{"goal_features", "0.5"}}, 2)).status, TrainStatus::kComplete);
  TrainRequest more;
  more.resume = true;
  more.out_dir = dir.file("split");
  more.episodes = 4;
  more.quiet = true;
  ASSERT_EQ(train(more).status, TrainStatus::kComplete);
  EXPECT_EQ(read_file(dir.file("split/policy.bin")), read_file(dir.file("whole/policy.bin")));
  EXPECT_EQ(read_file(dir.file("split/path.csv")), read_file(dir.file("whole/path.csv")));
}

}  // namespace
}  // namespace uavbench::rl
