#include "uavbench/rl/training/reverse_curriculum.hpp"

#include <gtest/gtest.h>

#include <set>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {
namespace {

ReverseCurriculum::Settings settings(double fraction, double threshold, int window, int step) {
  ReverseCurriculum::Settings s;
  s.fraction = fraction;
  s.threshold = threshold;
  s.window = window;
  s.step = step;
  return s;
}

TEST(ReverseCurriculumTest, StartsOneStepBeforeTheDemonstrationsEnd) {
  EXPECT_EQ(ReverseCurriculum(settings(1, 0.5, 4, 10), 101).current_start(), 90);
  EXPECT_EQ(ReverseCurriculum(settings(1, 0.5, 4, 10), 5).current_start(), 0);  // shorter than one step
}

TEST(ReverseCurriculumTest, MovesBackOnlyOnceTheWindowReachesTheThreshold) {
  ReverseCurriculum c(settings(1, 0.75, 4, 10), 101);
  // 2 of 4 clean: below 0.75, and a full window that stays below never moves.
  for (bool clean : {true, false, true, false, true, false}) c.record(90, clean);
  EXPECT_EQ(c.current_start(), 90);
  // The last four are now true, false, true, true: 3 of 4 = 0.75.
  c.record(90, true);
  c.record(90, true);
  EXPECT_EQ(c.current_start(), 80);
  // A new start begins with an empty window: three clean landings are not four.
  for (int i = 0; i < 3; ++i) c.record(80, true);
  EXPECT_EQ(c.current_start(), 80);
  c.record(80, true);
  EXPECT_EQ(c.current_start(), 70);
}

TEST(ReverseCurriculumTest, EpisodesFromAStartItLeftDoNotCount) {
  ReverseCurriculum c(settings(1, 0.5, 2, 10), 101);
  c.record(90, true);
  c.record(90, true);
  ASSERT_EQ(c.current_start(), 80);
  c.record(90, true);  // an episode that began before the move
  c.record(90, true);
  EXPECT_EQ(c.current_start(), 80);
}

TEST(ReverseCurriculumTest, EndsAtTheScenesStartAndThenStartsNoEpisode) {
  ReverseCurriculum c(settings(1, 0.5, 1, 40), 101);
  c.record(60, true);
  EXPECT_EQ(c.start_for_episode(7, 0), 20);
  c.record(20, true);
  EXPECT_EQ(c.current_start(), 0);
  EXPECT_TRUE(c.finished());
  // Every episode now starts from the scene's start, and counts as such.
  for (int episode = 0; episode < 100; ++episode) EXPECT_FALSE(c.start_for_episode(7, episode).has_value());
}

TEST(ReverseCurriculumTest, TheFractionOfEpisodesOnTheDemonstrationIsReproducible) {
  const ReverseCurriculum never(settings(0, 0.5, 4, 10), 101);
  const ReverseCurriculum always(settings(1, 0.5, 4, 10), 101);
  const ReverseCurriculum half(settings(0.5, 0.5, 4, 10), 101);
  int on_demo = 0;
  for (int episode = 0; episode < 1000; ++episode) {
    EXPECT_FALSE(never.start_for_episode(7, episode).has_value());
    EXPECT_EQ(always.start_for_episode(7, episode), 90);
    EXPECT_EQ(half.start_for_episode(7, episode), half.start_for_episode(7, episode));
    on_demo += half.start_for_episode(7, episode).has_value() ? 1 : 0;
  }
  EXPECT_NEAR(on_demo, 500, 60);  // binomial(1000, 0.5): 4 standard deviations
}

TEST(ReverseCurriculumTest, SaveAndLoadKeepTheStartAndTheWindow) {
  ReverseCurriculum a(settings(1, 0.75, 4, 10), 101);
  // Four clean landings move the start to 80; two more leave [clean, not] in its window.
  for (bool clean : {true, true, true, true, true, false}) a.record(a.current_start(), clean);
  ASSERT_EQ(a.current_start(), 80);
  BinaryWriter out;
  a.save(out);
  ReverseCurriculum b(settings(1, 0.75, 4, 10), 101);
  BinaryReader in(out.bytes(), "state");
  b.load(in);
  EXPECT_EQ(b.current_start(), a.current_start());
  // Both need the same further outcomes to move: the windows are the same.
  for (bool clean : {true, true}) {
    a.record(a.current_start(), clean);
    b.record(b.current_start(), clean);
  }
  EXPECT_EQ(a.current_start(), 70);
  EXPECT_EQ(b.current_start(), 70);
}

ReverseCurriculum::Settings with_exit_rate(double exit_rate) {
  ReverseCurriculum::Settings s = settings(1, 0.75, 4, 10);
  s.exit_rate = exit_rate;
  return s;
}

TEST(ReverseCurriculumTest, TheExitRateEndsItOnceTheScenesStartLandsThatOften) {
  ReverseCurriculum c(with_exit_rate(0.75), 101);
  // 2 of the last 4 from the scene's start: below 0.75, the start stays.
  for (bool landed : {true, false, true, false, true, false}) c.record_from_scene_start(landed);
  EXPECT_EQ(c.current_start(), 90);
  // The last four are now true, false, true, true: 3 of 4 = 0.75.
  c.record_from_scene_start(true);
  c.record_from_scene_start(true);
  EXPECT_TRUE(c.finished());
  EXPECT_FALSE(c.start_for_episode(7, 0).has_value());
}

TEST(ReverseCurriculumTest, ARateThatIsAWholeNumberOfLandingsAsksForThatNumber) {
  // 0.07 * 100 is 7.000000000000001 in doubles: 7 landings of 100 are 0.07.
  ReverseCurriculum c(settings(1, 0.07, 100, 10), 101);
  for (int i = 0; i < 100; ++i) c.record(90, i < 6);
  EXPECT_EQ(c.current_start(), 90) << "6 of 100";
  for (int i = 0; i < 100; ++i) c.record(90, i < 7);
  EXPECT_EQ(c.current_start(), 80) << "7 of 100";
}

TEST(ReverseCurriculumTest, WithoutAnExitRateTheScenesStartNeverEndsIt) {
  ReverseCurriculum c(with_exit_rate(0), 101);
  for (int i = 0; i < 100; ++i) c.record_from_scene_start(true);
  EXPECT_EQ(c.current_start(), 90);
}

TEST(ReverseCurriculumTest, SaveAndLoadKeepTheWindowFromTheScenesStart) {
  ReverseCurriculum a(with_exit_rate(0.75), 101);
  for (bool landed : {true, true, false}) a.record_from_scene_start(landed);
  BinaryWriter out;
  a.save(out);
  ReverseCurriculum b(with_exit_rate(0.75), 101);
  BinaryReader in(out.bytes(), "state");
  b.load(in);
  // [true, true, false] + true = 3 of 4 in both; without the saved window, b would need four.
  a.record_from_scene_start(true);
  b.record_from_scene_start(true);
  EXPECT_TRUE(a.finished());
  EXPECT_TRUE(b.finished());
}

TEST(ReverseCurriculumTest, WithoutAnExitRateTheSavedStateIsAsBefore) {
  ReverseCurriculum a(settings(1, 0.75, 4, 10), 101);
  ReverseCurriculum b(with_exit_rate(0.5), 101);
  a.record(90, true);
  b.record(90, true);
  BinaryWriter without, with;
  a.save(without);
  b.save(with);
  // current (8 bytes), the window's size (8) and one outcome (4); the exit rate adds an empty window (8).
  EXPECT_EQ(without.bytes().size(), 20u);
  EXPECT_EQ(with.bytes().size(), 28u);
}

TEST(ReverseCurriculumTest, AnAfterFractionKeepsThatShareOnTheDemonstrationOnceItIsOver) {
  ReverseCurriculum::Settings s = settings(1, 0.5, 1, 40);
  s.after_fraction = 0.25;
  ReverseCurriculum c(s, 101);
  // Before the end the after-fraction changes nothing: every episode starts at k.
  for (int episode = 0; episode < 50; ++episode) EXPECT_EQ(c.start_for_episode(7, episode), 60);
  c.record(60, true);
  c.record(20, true);
  ASSERT_TRUE(c.finished());
  int on_demo = 0;
  std::set<int> drawn;
  for (int episode = 0; episode < 1000; ++episode) {
    const std::optional<int> start = c.start_for_episode(7, episode);
    EXPECT_EQ(start, c.start_for_episode(7, episode));  // reproducible
    if (!start) continue;
    ++on_demo;
    drawn.insert(*start);
    EXPECT_GE(*start, 1);   // not the scene's start: that episode would count as one from it
    EXPECT_LE(*start, 60);  // not past where the curriculum began
  }
  EXPECT_NEAR(on_demo, 250, 55);  // binomial(1000, 0.25): 4 standard deviations
  EXPECT_EQ(*drawn.begin(), 1);
  EXPECT_EQ(*drawn.rbegin(), 60);
  EXPECT_GT(drawn.size(), 50u);
}

TEST(ReverseCurriculumTest, ADemonstrationWithoutStatesIsRefused) {
  EXPECT_THROW(ReverseCurriculum(settings(1, 0.5, 4, 10), 0), InputError);
}

}  // namespace
}  // namespace uavbench::rl
