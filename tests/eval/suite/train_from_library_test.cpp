// `train --demonstrations library:DIR` (issue 45, part 2), run as a user
// runs it: every clean entry of a library is a demonstration towards its own
// query's goal, the episodes that start on a demonstration start on the
// entry they draw, the run records the library as one demonstration record,
// and a resumed run is the uninterrupted one to the bit.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/queries/demonstration_library.hpp"
#include "uavbench/rl/training/demonstration.hpp"

namespace uavbench::eval {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

// A deterministic teacher (stopped by counts, not by the clock).
const std::string kTeacher = "ompl-rrt:30+nlopt-slsqp:60:starts=1:max_evaluations=40:refine=false";
const std::string kScene = "env1-random";
// A small SACHER, so that a few episodes take a moment.
const std::string kSmall =
    " --set hidden_units=16 --set batch_size=32 --set warmup_steps=50 --set eval_every=2 --set checkpoint_every=2"
    " --set buffer_capacity=20000 --quiet";

std::string curve_without_wall_time(const fs::path& dir) {
  std::istringstream in(read_file((dir / "curve.csv").string()));
  std::string line, result;
  while (std::getline(in, line)) result += line.substr(0, line.rfind(',')) + "\n";
  return result;
}

class TrainFromLibraryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    library_ = new TempDir;
    const CliRun built = run_cli("demos --scene " + kScene + " --teacher " + kTeacher + " --count 5 --seed 3 --out " +
                                 library_->file("lib"));
    ASSERT_EQ(built.exit_code, 0) << built.err;
  }
  static void TearDownTestSuite() {
    delete library_;
    library_ = nullptr;
  }
  static std::string library() { return library_->file("lib"); }
  static std::vector<LibraryEntry> clean_entries(int below = 1 << 30) {
    std::vector<LibraryEntry> clean;
    for (const LibraryEntry& e : read_library_entries(library())) {
      if (e.clean && e.index < below) clean.push_back(e);
    }
    return clean;
  }

  CliRun train(const std::string& out, int episodes, const std::string& extra = "") const {
    return run_cli("train --agent sacher --scene " + kScene + " --episodes " + std::to_string(episodes) +
                   " --seed 5 --demonstrations library:" + library() + kSmall + " --out " + dir.file(out) + " " + extra);
  }
  TrainRunRecord run_json(const std::string& out) const {
    return nlohmann::json::parse(read_file(dir.file(out) + "/run.json")).get<TrainRunRecord>();
  }

  static TempDir* library_;
  TempDir dir;
};

TempDir* TrainFromLibraryTest::library_ = nullptr;

TEST_F(TrainFromLibraryTest, TheLibraryIsOneRecordOfItsCleanEntriesAndTheirTeacherTime) {
  const std::vector<LibraryEntry> clean = clean_entries();
  ASSERT_GE(clean.size(), 2u) << "the fixture library needs two clean entries";
  const CliRun run = train("run", 2);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const TrainRunRecord record = run_json("run");
  ASSERT_EQ(record.demonstrations.size(), 1u);
  const DemonstrationRecord& library_record = record.demonstrations.front();
  EXPECT_EQ(library_record.source, "library:" + library());
  EXPECT_EQ(library_record.entries, static_cast<int>(clean.size()));
  // Planned in the scene the run trains in: all land clean there.
  EXPECT_EQ(library_record.entries_clean, static_cast<int>(clean.size()));
  EXPECT_TRUE(library_record.landed);
  EXPECT_FALSE(library_record.collided);
  EXPECT_EQ(library_record.planner, kTeacher);
  EXPECT_EQ(library_record.planner_status, "library");
  EXPECT_EQ(library_record.planner_seed, 3u);
  double teacher_s = 0.0, total_return = 0.0;
  int steps = 0;
  for (const LibraryEntry& e : clean) {
    teacher_s += e.planning_time_s;
    total_return += e.total_return;
    steps += e.steps;
  }
  EXPECT_NEAR(library_record.planning_time_s, teacher_s, 1e-9 * teacher_s);
  // The replays in training are the library's own replays, entry for entry.
  EXPECT_NEAR(library_record.episode_return, total_return / static_cast<double>(clean.size()), 1e-9);
  EXPECT_EQ(library_record.steps, steps);
}

TEST_F(TrainFromLibraryTest, EveryEpisodeOnADemonstrationStartsOnItsEntryTowardsItsGoal) {
  // Every episode starts on a demonstration, one state before the end of
  // the entry it draws: one step from its own query's landing square, so
  // that even the warm-up's random torques land there at once. Towards any
  // other goal (the scene's nominal one, or another entry's) it would not.
  const CliRun run = train("near-end", 8, "--set demo_starts=1 --set demo_start_step=1 --set demo_start_window=1000");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CsvTable curve = CsvTable::read(dir.file("near-end") + "/curve.csv");
  ASSERT_EQ(curve.rows(), 8u);
  for (std::size_t row = 0; row < curve.rows(); ++row) {
    EXPECT_EQ(curve.text(row, "random_start"), "1") << "episode " << row + 1;
    EXPECT_EQ(curve.text(row, "success"), "1") << "episode " << row + 1;
    EXPECT_LE(std::stoi(curve.text(row, "steps")), 2) << "episode " << row + 1;
  }
}

TEST_F(TrainFromLibraryTest, AResumedRunIsTheUninterruptedOneToTheBit) {
  ASSERT_EQ(train("whole", 6).exit_code, 0);
  ASSERT_EQ(train("halves", 3).exit_code, 0);
  const CliRun resumed = run_cli("train --resume " + dir.file("halves") + " --episodes 6 --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(curve_without_wall_time(dir.file("whole")), curve_without_wall_time(dir.file("halves")));
  EXPECT_EQ(read_file(dir.file("whole") + "/path.csv"), read_file(dir.file("halves") + "/path.csv"));
  EXPECT_EQ(read_file(dir.file("whole") + "/evals.csv"), read_file(dir.file("halves") + "/evals.csv"));
}

TEST_F(TrainFromLibraryTest, BehaviourCloningPreTrainingIsCountedWithTheRunsUpdates) {
  ASSERT_EQ(train("plain", 2).exit_code, 0);
  const CliRun pretrained = train("pretrained", 2, "--set bc_pretrain_updates=40");
  ASSERT_EQ(pretrained.exit_code, 0) << pretrained.err;
  const TrainRunRecord plain = run_json("plain"), with = run_json("pretrained");
  // The episodes fly other paths after it, so only the warm-up's share of
  // the updates is the same: compare the count with the steps flown.
  auto beyond_steps = [](const TrainRunRecord& r) {
    return static_cast<long long>(r.timings.updates) - static_cast<long long>(r.timings.env_steps);
  };
  EXPECT_EQ(beyond_steps(with), beyond_steps(plain) + 40);
  EXPECT_EQ(with.config.at("bc_pretrain_updates"), "40");
  EXPECT_EQ(plain.config.count("bc_pretrain_updates"), 0u);  // off: not recorded
  // And a resumed run does not pre-train again.
  ASSERT_EQ(train("pretrained-halves", 1, "--set bc_pretrain_updates=40").exit_code, 0);
  ASSERT_EQ(run_cli("train --resume " + dir.file("pretrained-halves") + " --episodes 2 --quiet").exit_code, 0);
  EXPECT_EQ(curve_without_wall_time(dir.file("pretrained")), curve_without_wall_time(dir.file("pretrained-halves")));
  EXPECT_EQ(run_json("pretrained-halves").timings.updates, with.timings.updates);
}

TEST_F(TrainFromLibraryTest, DaggerAsksTheTeacherAfterEveryKthFailureFromTheStartAndResumesToTheBit) {
  // Every episode from the scene's start; an untrained policy lands clean on
  // none, so each of them is a failure the teacher answers from.
  const std::string dagger = "--set demo_starts=0 --set demo_dagger_every=2 --set demo_dagger_teacher=" + kTeacher;
  const CliRun run = train("dagger", 6, dagger);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const TrainRunRecord record = run_json("dagger");
  ASSERT_EQ(record.demonstrations.size(), 2u);
  const DemonstrationRecord& labels = record.demonstrations.back();
  EXPECT_EQ(labels.source, "dagger:" + kTeacher);
  EXPECT_EQ(labels.planner, kTeacher);
  const CsvTable curve = CsvTable::read(dir.file("dagger") + "/curve.csv");
  int failures = 0;
  for (std::size_t row = 0; row < curve.rows(); ++row) {
    failures += curve.text(row, "success") == "1" && curve.text(row, "collided") == "0" ? 0 : 1;
  }
  EXPECT_EQ(labels.entries, failures / 2);
  EXPECT_GE(labels.entries, 1);
  EXPECT_LE(labels.entries_clean, labels.entries);
  EXPECT_GT(labels.planning_time_s, 0.0);
  EXPECT_EQ(record.config.at("demo_dagger_teacher"), kTeacher);
  // The teacher stops by counts: the labels, and so the run, are the same after a resume.
  ASSERT_EQ(train("dagger-halves", 3, dagger).exit_code, 0);
  const CliRun resumed = run_cli("train --resume " + dir.file("dagger-halves") + " --episodes 6 --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(curve_without_wall_time(dir.file("dagger")), curve_without_wall_time(dir.file("dagger-halves")));
  EXPECT_EQ(read_file(dir.file("dagger") + "/path.csv"), read_file(dir.file("dagger-halves") + "/path.csv"));
  EXPECT_EQ(run_json("dagger-halves").demonstrations.back().entries, labels.entries);
  // Without a teacher, DAgger is refused in one line.
  const CliRun refused = train("no-teacher", 1, "--set demo_dagger_every=2");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("demo_dagger_every needs a demo_dagger_teacher"), std::string::npos) << refused.err;
}

TEST_F(TrainFromLibraryTest, ACountAfterTheDirectoryTakesTheEntriesBelowIt) {
  const std::vector<LibraryEntry> first_two = clean_entries(2);
  ASSERT_FALSE(first_two.empty());
  const CliRun run = run_cli("train --agent sacher --scene " + kScene + " --episodes 1 --seed 5 --demonstrations library:" +
                             library() + ":2" + kSmall + " --out " + dir.file("two"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const TrainRunRecord record = run_json("two");
  ASSERT_EQ(record.demonstrations.size(), 1u);
  EXPECT_EQ(record.demonstrations.front().entries, static_cast<int>(first_two.size()));
  EXPECT_EQ(record.demonstrations.front().source, "library:" + library() + ":2");
}

TEST_F(TrainFromLibraryTest, WhatIsNotALibraryOfTheSceneIsOneLineAndNoRun) {
  struct Case {
    std::string spec, scene, says;
  };
  const std::vector<Case> cases = {
      {"library:", kScene, "no directory after 'library:'"},
      {"library:" + dir.file("none"), kScene, "library.json"},
      {"library:" + library(), "env2-random", "a library of scene 'env1-random', not of 'env2-random'"},
      {"library:" + library() + ":0", kScene, "N must be at least 1"},
  };
  for (const Case& c : cases) {
    const CliRun run = run_cli("train --agent sacher --scene " + c.scene + " --episodes 1 --seed 5 --demonstrations " +
                               c.spec + kSmall + " --out " + dir.file("refused"));
    EXPECT_NE(run.exit_code, 0) << c.spec;
    EXPECT_NE(run.err.find(c.says), std::string::npos) << c.spec << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(dir.file("refused"))) << c.spec;
  }
}

TEST(LibrarySourceTest, TheSpecNamesTheDirectoryAndAnOptionalCount) {
  const rl::DemonstrationSource all = rl::parse_demonstration_source("library:results/libraries/x");
  EXPECT_TRUE(all.from_library());
  EXPECT_FALSE(all.from_planner());
  EXPECT_EQ(all.library, "results/libraries/x");
  EXPECT_EQ(all.library_entries, 0);
  const rl::DemonstrationSource some = rl::parse_demonstration_source("library:x:1600");
  EXPECT_EQ(some.library, "x");
  EXPECT_EQ(some.library_entries, 1600);
  // A last field that is not digits alone belongs to the directory's name.
  EXPECT_EQ(rl::parse_demonstration_source("library:a:b").library, "a:b");
  EXPECT_EQ(rl::parse_demonstration_source("library:a:12x").library, "a:12x");
}

}  // namespace
}  // namespace uavbench::eval
