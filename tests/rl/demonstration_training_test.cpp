// Training with demonstrations (docs/learners.md, "Demonstrations"): the
// trainer's side of issue 14. The demonstration is env1's zero-torque
// flight, which lands (DemonstrationTest.TheZeroTorqueFlightOfEnv1LandsWithThePapersReturn).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench::rl {
namespace {

std::string curve_without_wall_time(const std::string& dir) {
  std::istringstream in(read_file(dir + "/curve.csv"));
  std::string line, result;
  while (std::getline(in, line)) result += line.substr(0, line.rfind(',')) + "\n";
  return result;
}

class DemonstrationTrainingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const Path landing = fly(load_scene("env1"), std::vector<double>{}).path;
    demo_file = dir.file("zero-torque.csv");
    write_path_csv(landing, demo_file);
  }

  // A small SACHER on env1 with the landing demonstration: the first
  // episodes start near its end (demo_starts 1 would start every one there).
  TrainRequest request(const std::string& name, int episodes) const {
    TrainRequest r;
    r.agent = "sacher";
    r.scene = "env1";
    r.episodes = episodes;
    r.seed = 5;
    r.seed_given = true;
    r.out_dir = dir.file(name);
    r.settings = {{"hidden_units", "16"}, {"batch_size", "32"},      {"warmup_steps", "50"},
                  {"eval_every", "2"},    {"checkpoint_every", "2"}, {"buffer_capacity", "20000"}};
    r.quiet = true;
    DemonstrationInput demo;
    demo.spec = demo_file;
    demo.path = read_path_csv(demo_file);
    r.demonstrations.push_back(demo);
    return r;
  }

  testing::TempDir dir;
  std::string demo_file;
};

TEST_F(DemonstrationTrainingTest, RunJsonRecordsEveryDemonstrationWithItsReplay) {
  ASSERT_EQ(train(request("run", 2)).status, TrainStatus::kComplete);
  const TrainRunRecord run = nlohmann::json::parse(read_file(dir.file("run") + "/run.json")).get<TrainRunRecord>();
  ASSERT_EQ(run.demonstrations.size(), 1u);
  const DemonstrationRecord& demo = run.demonstrations.front();
  EXPECT_EQ(demo.source, demo_file);
  EXPECT_TRUE(demo.landed);
  EXPECT_FALSE(demo.collided);
  EXPECT_EQ(demo.steps, 141);
  EXPECT_NEAR(demo.episode_return, -28.768, 1e-3);  // the straight ideal path of Fig. 2
  EXPECT_TRUE(demo.planner.empty());
  EXPECT_FALSE(demo.on_scene.has_value());  // trained in the scene's own: one replay says it all
  // The demonstration settings are recorded, as the run used them.
  EXPECT_EQ(run.config.at("demo_fraction"), "0.25");
  EXPECT_EQ(run.config.at("demo_starts"), "0.5");
  // Ours, off: not recorded, so that the config of a run from before they existed reads the same.
  EXPECT_EQ(run.config.count("demo_start_jitter"), 0u);
  EXPECT_EQ(run.config.count("demo_starts_after"), 0u);
}

TEST_F(DemonstrationTrainingTest, WithAMarginTheDemonstrationIsScoredOnTheScenesOwnToo) {
  TrainRequest r = request("margin", 2);
  r.settings.push_back({"landing_margin", "0.19"});  // a 1 cm half-width square: later, if at all
  ASSERT_EQ(train(r).status, TrainStatus::kComplete);
  const TrainRunRecord run = nlohmann::json::parse(read_file(dir.file("margin") + "/run.json")).get<TrainRunRecord>();
  ASSERT_EQ(run.demonstrations.size(), 1u);
  const DemonstrationRecord& demo = run.demonstrations.front();
  ASSERT_TRUE(demo.on_scene.has_value());
  // On the scene's own it is the plain replay; in the training scene it flew on to the smaller square.
  EXPECT_NEAR(demo.on_scene->episode_return, -28.768, 1e-3);
  EXPECT_TRUE(demo.on_scene->landed);
  EXPECT_FALSE(demo.on_scene->collided);
  EXPECT_NE(demo.steps, 141);
  EXPECT_NEAR(demo.scene_replay().episode_return, -28.768, 1e-3);
}

TEST_F(DemonstrationTrainingTest, ADemonstrationThatMissesIsKeptWithOneWarningLine) {
  // A constant turn on env1 flies past the landing square.
  const Path missing = fly(load_scene("env1"), std::vector<double>(140, 0.3)).path;
  const std::string file = dir.file("turn.csv");
  write_path_csv(missing, file);
  TrainRequest r = request("misses", 1);
  r.demonstrations.front().spec = file;
  r.demonstrations.front().path = missing;
  ::testing::internal::CaptureStderr();
  const TrainResult result = train(r);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(result.status, TrainStatus::kComplete);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind("train: warning: demonstration " + file + " does not land", 0), 0u) << err;
  const TrainRunRecord run =
      nlohmann::json::parse(read_file(dir.file("misses") + "/run.json")).get<TrainRunRecord>();
  ASSERT_EQ(run.demonstrations.size(), 1u);
  EXPECT_FALSE(run.demonstrations.front().landed);
}

TEST_F(DemonstrationTrainingTest, WithoutDemonstrationsNothingOfThemIsRecorded) {
  TrainRequest r = request("plain", 2);
  r.demonstrations.clear();
  ASSERT_EQ(train(r).status, TrainStatus::kComplete);
  const nlohmann::json run = nlohmann::json::parse(read_file(dir.file("plain") + "/run.json"));
  EXPECT_FALSE(run.contains("demonstrations"));
  for (const auto& [key, value] : run.at("config").items()) EXPECT_FALSE(is_demonstration_setting(key)) << key;
  EXPECT_FALSE(CsvTable::read(dir.file("plain") + "/curve.csv").has_column("random_start"));
}

TEST_F(DemonstrationTrainingTest, EpisodesStartedOnTheDemonstrationAreMarked) {
  TrainRequest r = request("starts", 6);
  r.settings.push_back({"demo_starts", "1"});
  ASSERT_EQ(train(r).status, TrainStatus::kComplete);
  const CsvTable curve = CsvTable::read(dir.file("starts") + "/curve.csv");
  ASSERT_TRUE(curve.has_column("random_start"));
  for (double marked : curve.numbers("random_start")) EXPECT_EQ(marked, 1.0);
  // Started 10 states before the demonstration's end, the episodes are short.
  for (double steps : curve.numbers("steps")) EXPECT_LT(steps, 141.0);
  // Evaluations fly from the scene's start: the final path begins there.
  const Path path = read_path_csv(dir.file("starts") + "/path.csv");
  const Path demo = read_path_csv(demo_file);
  EXPECT_EQ(path.samples.front().state, demo.samples.front().state);
}

// The exit rate counts only episodes flown from the scene's start. Here
// every episode starts on the demonstration, so none counts and the
// curriculum never ends early: were the landings from the demonstration
// counted, two of them would end it (window 2, exit rate 0.5) and the
// episodes after would fly from the scene's start.
TEST_F(DemonstrationTrainingTest, LandingsFromTheDemonstrationDoNotEndTheCurriculum) {
  TrainRequest r = request("exit", 8);
  r.settings.push_back({"demo_starts", "1"});
  r.settings.push_back({"demo_start_window", "2"});
  r.settings.push_back({"demo_start_step", "1"});
  r.settings.push_back({"demo_start_exit_rate", "0.5"});
  ASSERT_EQ(train(r).status, TrainStatus::kComplete);
  const CsvTable curve = CsvTable::read(dir.file("exit") + "/curve.csv");
  ASSERT_EQ(curve.rows(), 8u);
  ASSERT_EQ(curve.number(0, "success") + curve.number(1, "success"), 2.0) << "the test needs the first two to land";
  for (double marked : curve.numbers("random_start")) EXPECT_EQ(marked, 1.0);
}

TEST_F(DemonstrationTrainingTest, TheDemonstrationsOutliveAFullRingOfTheMainBuffer) {
  // A main buffer of 100 transitions wraps in the first episode; the
  // demonstrations' buffer keeps its 141 (1 + m) transitions: resumed from
  // the state, the run goes on exactly as an uninterrupted one, which it
  // could not if they had been lost.
  TrainRequest r = request("ring", 4);
  for (auto& [key, value] : r.settings) {
    if (key == "buffer_capacity") value = "100";
  }
  r.settings.push_back({"her", "episode"});
  ASSERT_EQ(train(r).status, TrainStatus::kComplete);
  const TrainRunRecord run = nlohmann::json::parse(read_file(dir.file("ring") + "/run.json")).get<TrainRunRecord>();
  ASSERT_EQ(run.demonstrations.size(), 1u);
  EXPECT_GT(run.timings.env_steps, 100u);
  // The saved state holds both buffers: 100 of experience, 141 * 5 of the demonstration.
  const std::uintmax_t with_demo = std::filesystem::file_size(dir.file("ring") + "/training_state.bin");
  TrainRequest plain = r;
  plain.out_dir = dir.file("ring-plain");
  plain.demonstrations.clear();
  ASSERT_EQ(train(plain).status, TrainStatus::kComplete);
  const std::uintmax_t without = std::filesystem::file_size(dir.file("ring-plain") + "/training_state.bin");
  const std::uintmax_t transition_bytes = (2 * 8 + 1 + 2) * sizeof(float);  // s, s', a, r, done at least
  EXPECT_GE(with_demo, without + 141u * 5u * transition_bytes);
}

TEST_F(DemonstrationTrainingTest, LossesSayHowMuchOfTheDemonstrationsTheQFilterCloned) {
  TrainRequest cloning = request("cloning", 4);
  cloning.settings.push_back({"bc_weight", "10"});
  ASSERT_EQ(train(cloning).status, TrainStatus::kComplete);
  ASSERT_EQ(train(request("plain", 4)).status, TrainStatus::kComplete);
  const CsvTable with = CsvTable::read(dir.file("cloning") + "/losses.csv");
  const CsvTable without = CsvTable::read(dir.file("plain") + "/losses.csv");
  ASSERT_EQ(with.rows(), 4u);
  bool some = false;
  for (std::size_t row = 0; row < with.rows(); ++row) {
    if (without.number(row, "updates") > 0.0) {
      EXPECT_EQ(without.number(row, "cloned"), 0.0);  // bc_weight 0
    }
    if (with.number(row, "updates") == 0.0) continue;
    EXPECT_GE(with.number(row, "cloned"), 0.0);
    EXPECT_LE(with.number(row, "cloned"), 1.0);
    some = some || with.number(row, "cloned") > 0.0;
  }
  EXPECT_TRUE(some) << "the Q-filter cloned nothing in any episode";
}

TEST_F(DemonstrationTrainingTest, ResumeWithDemonstrationsContinuesExactly) {
  TrainRequest full = request("full", 6);
  full.settings.push_back({"her", "episode"});
  ASSERT_EQ(train(full).status, TrainStatus::kComplete);
  TrainRequest part = request("part", 6);
  part.settings.push_back({"her", "episode"});
  request_training_stop();
  const TrainResult stopped = train(part);
  clear_training_stop();
  ASSERT_EQ(stopped.status, TrainStatus::kInterrupted);
  TrainRequest resume;
  resume.out_dir = dir.file("part");
  resume.resume = true;
  resume.quiet = true;
  ASSERT_EQ(train(resume).status, TrainStatus::kComplete);
  EXPECT_EQ(curve_without_wall_time(dir.file("part")), curve_without_wall_time(dir.file("full")));
  EXPECT_EQ(read_file(dir.file("part") + "/evals.csv"), read_file(dir.file("full") + "/evals.csv"));
  EXPECT_EQ(read_file(dir.file("part") + "/path.csv"), read_file(dir.file("full") + "/path.csv"));
  EXPECT_EQ(read_file(dir.file("part") + "/policy.bin"), read_file(dir.file("full") + "/policy.bin"));
  EXPECT_EQ(read_file(dir.file("part") + "/losses.csv"), read_file(dir.file("full") + "/losses.csv"));
  // The resumed run still records its demonstration.
  const TrainRunRecord run = nlohmann::json::parse(read_file(dir.file("part") + "/run.json")).get<TrainRunRecord>();
  EXPECT_EQ(run.demonstrations.size(), 1u);
}

// Which episodes started on the demonstration depends on where the
// curriculum was then, so a resumed run cannot draw it again: here every
// episode starts on it until the curriculum is over (after two), and a run
// resumed after that must still mark those two.
TEST_F(DemonstrationTrainingTest, ResumeKeepsWhichEpisodesStartedOnTheDemonstration) {
  const std::vector<std::pair<std::string, std::string>> fast_curriculum = {
      {"demo_starts", "1"}, {"demo_start_window", "1"}, {"demo_start_threshold", "0"}, {"demo_start_step", "100"}};
  TrainRequest full = request("full", 8);
  TrainRequest part = request("part", 4);
  for (const auto& setting : fast_curriculum) {
    full.settings.push_back(setting);
    part.settings.push_back(setting);
  }
  ASSERT_EQ(train(full).status, TrainStatus::kComplete);
  ASSERT_EQ(train(part).status, TrainStatus::kComplete);
  TrainRequest resume;
  resume.out_dir = dir.file("part");
  resume.resume = true;
  resume.episodes = 8;
  resume.quiet = true;
  ASSERT_EQ(train(resume).status, TrainStatus::kComplete);
  const CsvTable curve = CsvTable::read(dir.file("full") + "/curve.csv");
  ASSERT_EQ(curve.rows(), 8u);
  EXPECT_EQ(curve.number(0, "random_start"), 1.0);
  EXPECT_EQ(curve.number(7, "random_start"), 0.0);
  EXPECT_EQ(CsvTable::read(dir.file("part") + "/curve.csv").numbers("random_start"), curve.numbers("random_start"));
}

// Jittered starts, and starts on the demonstration after its curriculum is
// over. A step longer than the demonstration leaves no curriculum at all;
// with demo_starts_after 1 every episode still starts on the demonstration,
// and with jitter from beside it.
TEST_F(DemonstrationTrainingTest, AfterTheCurriculumJitteredStartsStayOnTheDemonstration) {
  const std::vector<std::pair<std::string, std::string>> fast_curriculum = {
      {"demo_starts", "1"}, {"demo_start_step", "200"}, {"demo_starts_after", "1"},
      {"warmup_steps", "100000"}};  // the same random torques in both runs
  TrainRequest on_line = request("on-line", 8);
  TrainRequest beside = request("beside", 8);
  for (const auto& setting : fast_curriculum) {
    on_line.settings.push_back(setting);
    beside.settings.push_back(setting);
  }
  beside.settings.push_back({"demo_start_jitter", "0.5"});
  beside.settings.push_back({"demo_start_heading_jitter", "0.3"});
  // With a ramp far longer than the scene the offsets shrink to nothing.
  TrainRequest ramped = beside;
  ramped.out_dir = dir.file("ramped");
  ramped.settings.push_back({"demo_start_jitter_ramp", "1e4"});
  ASSERT_EQ(train(on_line).status, TrainStatus::kComplete);
  ASSERT_EQ(train(beside).status, TrainStatus::kComplete);
  ASSERT_EQ(train(ramped).status, TrainStatus::kComplete);
  const CsvTable a = CsvTable::read(dir.file("on-line") + "/curve.csv");
  const CsvTable b = CsvTable::read(dir.file("beside") + "/curve.csv");
  ASSERT_EQ(a.rows(), 8u);
  for (double marked : a.numbers("random_start")) EXPECT_EQ(marked, 1.0);
  // The same states of the demonstration (the draws do not depend on the
  // jitter), so the same lengths left to fly; the returns differ.
  EXPECT_EQ(a.numbers("random_start"), b.numbers("random_start"));
  int differ = 0;
  for (std::size_t row = 0; row < a.rows(); ++row) {
    differ += a.number(row, "return") != b.number(row, "return") ? 1 : 0;
  }
  EXPECT_GE(differ, 7);
  // Offsets of at most 0.3% of the jitter (28 m / 1e4) move the returns by
  // a small part of what the full jitter moves them.
  const CsvTable c = CsvTable::read(dir.file("ramped") + "/curve.csv");
  double full = 0.0, ramp = 0.0;
  for (std::size_t row = 0; row < a.rows(); ++row) {
    full = std::max(full, std::abs(b.number(row, "return") - a.number(row, "return")));
    ramp = std::max(ramp, std::abs(c.number(row, "return") - a.number(row, "return")));
  }
  EXPECT_LT(ramp, 0.05 * full) << "full jitter moved a return by " << full << ", the ramped one by " << ramp;
  const TrainRunRecord run =
      nlohmann::json::parse(read_file(dir.file("beside") + "/run.json")).get<TrainRunRecord>();
  EXPECT_EQ(run.config.at("demo_start_jitter"), "0.5");
  EXPECT_EQ(run.config.at("demo_start_heading_jitter"), "0.3");
  EXPECT_EQ(run.config.at("demo_starts_after"), "1");
}

TEST_F(DemonstrationTrainingTest, ResumeRefusesNewDemonstrations) {
  ASSERT_EQ(train(request("refuse", 2)).status, TrainStatus::kComplete);
  TrainRequest resume = request("refuse", 4);
  resume.agent.clear();
  resume.scene.clear();
  resume.settings.clear();
  resume.resume = true;
  EXPECT_THROW(train(resume), InputError);
}

class DemonstrationCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("UAVBENCH_CLI")) GTEST_SKIP() << "UAVBENCH_CLI not set (run through ctest)";
  }
};

TEST_F(DemonstrationCommandTest, AFileThatIsNotAPathIsRefusedWithOneLine) {
  testing::TempDir dir;
  const std::string not_a_path = dir.write("notes.csv", "a,b\n1,2\n");
  const testing::CliRun r = testing::run_cli("train --agent sacher --scene env1 --episodes 1 --seed 1 --out " +
                                             dir.file("run") + " --demonstrations " + not_a_path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("uavbench: error: --demonstrations " + not_a_path + ": not a path file", 0), 0u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("run") + "/run.json"));
}

TEST_F(DemonstrationCommandTest, ResumeRefusesDemonstrationsWithOneLine) {
  testing::TempDir dir;
  const testing::CliRun r = testing::run_cli("train --resume " + dir.file("run") + " --demonstrations planner:zero-torque");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("cannot resume with --demonstrations"), std::string::npos) << r.err;
}

TEST_F(DemonstrationCommandTest, APlannerDemonstrationIsPlannedAndRecorded) {
  testing::TempDir dir;
  const testing::CliRun r = testing::run_cli(
      "train --agent sacher --scene env1 --episodes 1 --seed 1 --quiet --set hidden_units=16 --set batch_size=16 "
      "--set warmup_steps=20 --out " +
      dir.file("run") + " --demonstrations planner:zero-torque:1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TrainRunRecord run = nlohmann::json::parse(read_file(dir.file("run") + "/run.json")).get<TrainRunRecord>();
  ASSERT_EQ(run.demonstrations.size(), 1u);
  const DemonstrationRecord& demo = run.demonstrations.front();
  EXPECT_EQ(demo.source, "planner:zero-torque:1");
  EXPECT_EQ(demo.planner, "zero-torque");
  EXPECT_EQ(demo.time_limit_s, 1.0);
  EXPECT_TRUE(demo.landed);  // env1's zero-torque flight lands
  EXPECT_GE(demo.planning_time_s, 0.0);
  EXPECT_NE(run.command_line.find("--demonstrations planner:zero-torque:1"), std::string::npos);
}

}  // namespace
}  // namespace uavbench::rl
