#include "uavbench/rl/training/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"
#include "uavbench/rl/training/checkpoint.hpp"
#include "uavbench/rl/training/training_log.hpp"

namespace uavbench::rl {
namespace {

constexpr double kReplayTolerance = 1e-9;
constexpr int kEpisodes = 4;

// curve.csv without its wall_s column (measured time, the one column that
// may differ between identical runs).
std::string curve_without_wall_time(const std::string& dir) {
  std::istringstream in(read_file(dir + "/curve.csv"));
  std::string line, result;
  while (std::getline(in, line)) result += line.substr(0, line.rfind(',')) + "\n";
  return result;
}

class TrainerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root = std::filesystem::temp_directory_path() / ("uavbench_trainer_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root);
    straight = train(request("straight"));
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(root); }

  // A small SACHER on env1: tiny networks, a warm-up shorter than the first
  // episode (so that a stop after it has acted and updated: the agent's
  // noise state then matters for an exact resume), frequent evaluations and
  // checkpoints, so four episodes exercise everything.
  static TrainRequest request(const std::string& name) {
    TrainRequest r;
    r.agent = "sacher";
    r.scene = "env1";
    r.episodes = kEpisodes;
    r.seed = 3;
    r.seed_given = true;
    r.out_dir = (root / name).string();
    r.settings = {{"hidden_units", "16"}, {"batch_size", "32"}, {"warmup_steps", "50"},
                  {"eval_every", "2"},    {"checkpoint_every", "2"}, {"buffer_capacity", "20000"}};
    r.quiet = true;
    return r;
  }
  static std::string dir(const std::string& name) { return (root / name).string(); }

  static inline std::filesystem::path root;
  static inline TrainResult straight;
};

TEST_F(TrainerTest, WritesEveryOutputOfTheContract) {
  EXPECT_EQ(straight.status, TrainStatus::kComplete);
  EXPECT_EQ(straight.episodes_done, kEpisodes);
  for (const char* name : {"curve.csv", "evals.csv", "losses.csv", "policy.bin", "best.bin", "path.csv", "run.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir("straight") + "/" + name)) << name;
  }
  const std::string curve = read_file(dir("straight") + "/curve.csv");
  EXPECT_EQ(curve.substr(0, curve.find('\n')), "episode,steps,return,success,collided,wall_s");
  const std::string evals = read_file(dir("straight") + "/evals.csv");
  EXPECT_EQ(evals.substr(0, evals.find('\n')), "episode,return,success,steps,collided");
  EXPECT_EQ(std::count(evals.begin(), evals.end(), '\n'), 1 + kEpisodes / 2);  // header + every 2nd episode
  const auto run = nlohmann::json::parse(read_file(dir("straight") + "/run.json"));
  EXPECT_EQ(run["status"], "complete");
  EXPECT_EQ(run["seed"], 3);
  EXPECT_EQ(run["config"]["her"], "episode");  // sacher = SAC + HER
  EXPECT_EQ(run["config"]["hidden_units"], "16");
}

TEST(LossAveragerTest, TheActorsNumbersAreAveragedOverItsStepsOnly) {
  // As TD3 with a policy delay of 2: the first update takes no actor step.
  LossAverager average;
  UpdateLosses critic_only;
  critic_only.critic = 1.0;
  critic_only.alpha = 0.5;
  UpdateLosses both;
  both.critic = 3.0;
  both.alpha = 0.25;
  both.actor_step = true;
  both.actor = -2.0;
  both.q = 7.0;
  both.cloned = 0.75;
  average.add(critic_only);
  average.add(both);
  const LossRow row = average.row(9);
  EXPECT_EQ(row.episode, 9);
  EXPECT_EQ(row.updates, 2);
  EXPECT_DOUBLE_EQ(row.critic, 2.0);
  EXPECT_DOUBLE_EQ(row.actor, -2.0);
  EXPECT_DOUBLE_EQ(row.alpha, 0.25);  // the last one
  EXPECT_DOUBLE_EQ(row.q, 7.0);
  EXPECT_DOUBLE_EQ(row.cloned, 0.75);
  // No update (warm-up): the numbers are unmeasured, blank in the file.
  const LossRow none = LossAverager().row(1);
  EXPECT_TRUE(std::isnan(none.critic) && std::isnan(none.actor) && std::isnan(none.alpha));
  EXPECT_EQ(losses_csv({none}), "episode,updates,critic_loss,actor_loss,alpha,q,cloned\n1,0,,,,,\n");
}

TEST_F(TrainerTest, LossesHaveARowPerEpisodeAndCountEveryUpdate) {
  const CsvTable losses = CsvTable::read(dir("straight") + "/losses.csv");
  ASSERT_EQ(losses.rows(), static_cast<std::size_t>(kEpisodes));
  const auto run = nlohmann::json::parse(read_file(dir("straight") + "/run.json"));
  double updates = 0.0;
  for (std::size_t row = 0; row < losses.rows(); ++row) {
    EXPECT_EQ(losses.number(row, "episode"), static_cast<double>(row + 1));
    updates += losses.number(row, "updates");
    if (losses.number(row, "updates") == 0.0) continue;
    EXPECT_GE(losses.number(row, "critic_loss"), 0.0);  // a mean of squares
    EXPECT_GT(losses.number(row, "alpha"), 0.0);
    EXPECT_EQ(losses.number(row, "cloned"), 0.0);  // no demonstrations
  }
  EXPECT_EQ(updates, run["timings"]["updates"].get<double>());
  EXPECT_GT(updates, 0.0) << "no update ran: nothing is checked";
}

TEST_F(TrainerTest, PathReplaysToTheReportedReturn) {
  const Scene scene = load_scene("env1");
  const Path path = read_path_csv(dir("straight") + "/path.csv");
  const Flight flight = replay(scene, path);
  EXPECT_LT(max_state_difference(flight.path, path), kReplayTolerance);
  EXPECT_NEAR(flight.total_return, straight.final_return, kReplayTolerance);
  const auto run = nlohmann::json::parse(read_file(dir("straight") + "/run.json"));
  EXPECT_NEAR(run["results"]["final_return"].get<double>(), flight.total_return, kReplayTolerance);
}

TEST_F(TrainerTest, SameSeedGivesTheSameCurve) {
  train(request("again"));
  EXPECT_EQ(curve_without_wall_time(dir("again")), curve_without_wall_time(dir("straight")));
  EXPECT_EQ(read_file(dir("again") + "/evals.csv"), read_file(dir("straight") + "/evals.csv"));
  EXPECT_EQ(read_file(dir("again") + "/path.csv"), read_file(dir("straight") + "/path.csv"));
}

TEST_F(TrainerTest, StopSavesACheckpointAndResumeContinuesExactly) {
  // A stop request (what SIGINT/SIGTERM send) ends the run after its first
  // episode with a checkpoint; resuming it ends where the straight run did.
  request_training_stop();
  const TrainResult stopped = train(request("stopped"));
  clear_training_stop();
  EXPECT_EQ(stopped.status, TrainStatus::kInterrupted);
  EXPECT_EQ(stopped.episodes_done, 1);
  EXPECT_TRUE(std::filesystem::exists(dir("stopped") + "/training_state.bin"));

  TrainRequest resume;
  resume.out_dir = dir("stopped");
  resume.resume = true;
  resume.quiet = true;
  const TrainResult resumed = train(resume);
  EXPECT_EQ(resumed.status, TrainStatus::kComplete);
  EXPECT_EQ(curve_without_wall_time(dir("stopped")), curve_without_wall_time(dir("straight")));
  EXPECT_EQ(read_file(dir("stopped") + "/path.csv"), read_file(dir("straight") + "/path.csv"));
  EXPECT_EQ(read_file(dir("stopped") + "/losses.csv"), read_file(dir("straight") + "/losses.csv"));
}

TEST_F(TrainerTest, ExploringStartsMarkTheirEpisodesAndResumeExactly) {
  // env2 (obstacles), half the episodes from a random free start: they are
  // marked in curve.csv and drawn the same when a run is resumed.
  auto explore = [&](const std::string& name, int episodes) {
    TrainRequest r = request(name);
    r.scene = "env2";
    r.episodes = episodes;
    r.settings.push_back({"exploring_starts", "0.5"});
    return r;
  };
  const TrainResult full = train(explore("explore", 12));
  ASSERT_EQ(full.status, TrainStatus::kComplete);
  const CsvTable curve = CsvTable::read(dir("explore") + "/curve.csv");
  ASSERT_TRUE(curve.has_column("random_start"));
  const std::vector<double> marked = curve.numbers("random_start");
  const int random_starts = static_cast<int>(std::count(marked.begin(), marked.end(), 1.0));
  EXPECT_GE(random_starts, 2);
  EXPECT_LE(random_starts, 10);
  EXPECT_EQ(std::count(marked.begin(), marked.end(), 0.0), 12 - random_starts);
  // The same seed stopped after 6 episodes and resumed: the same curve.
  ASSERT_EQ(train(explore("explore-part", 6)).status, TrainStatus::kComplete);
  TrainRequest resume;
  resume.out_dir = dir("explore-part");
  resume.resume = true;
  resume.episodes = 12;
  resume.quiet = true;
  ASSERT_EQ(train(resume).status, TrainStatus::kComplete);
  EXPECT_EQ(curve_without_wall_time(dir("explore-part")), curve_without_wall_time(dir("explore")));
  // Its evaluations at episodes 2, 4 and 6 came back from the training state.
  EXPECT_EQ(read_file(dir("explore-part") + "/evals.csv"), read_file(dir("explore") + "/evals.csv"));
  // Evaluations fly from the scene's start: the final path begins there.
  const Path path = read_path_csv(dir("explore") + "/path.csv");
  EXPECT_DOUBLE_EQ(path.samples.front().state.x, 20.0);
  EXPECT_DOUBLE_EQ(path.samples.front().state.y, 20.0);
}

TEST_F(TrainerTest, EvaluationsRecordWhetherThePathCollided) {
  // On env2a (v1 = 8) no path can turn away from the obstacle at (15, 15)
  // in time, so every evaluation collides; the last one flew the final
  // policy, whose path replays to the same return and collision.
  TrainRequest r = request("collides");
  r.scene = "env2a";
  ASSERT_EQ(train(r).status, TrainStatus::kComplete);
  const CsvTable evals = CsvTable::read(dir("collides") + "/evals.csv");
  ASSERT_EQ(evals.rows(), static_cast<std::size_t>(kEpisodes / 2));
  for (std::size_t row = 0; row < evals.rows(); ++row) EXPECT_EQ(evals.number(row, "collided"), 1.0) << row;
  const Flight flight = replay(load_scene("env2a"), read_path_csv(dir("collides") + "/path.csv"));
  EXPECT_TRUE(flight.collided);
  EXPECT_NEAR(evals.number(evals.rows() - 1, "return"), flight.total_return, kReplayTolerance);
}

TEST_F(TrainerTest, ADirectoryWithARunIsNotOverwritten) {
  EXPECT_THROW(train(request("straight")), InputError);
}

TEST_F(TrainerTest, UnknownSettingIsRefusedWithTheKnownOnes) {
  TrainRequest r = request("unknown");
  r.settings.push_back({"learning_rat", "1e-3"});
  try {
    train(r);
    ADD_FAILURE() << "trained with an unknown setting";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("learning_rate"), std::string::npos) << e.what();
  }
}

TEST_F(TrainerTest, DivergenceStopsTheRunAndKeepsTheLastGoodCheckpoint) {
  // Shaping weights at the scene's limit and the largest learning rate: the
  // first updates after the warm-up (which spans episode 1, checkpointed)
  // blow the losses up to non-finite numbers.
  Scene scene = load_scene("env1");
  scene.reward.k1 = 1e6;
  scene.reward.k2 = 1e6;
  const std::string scene_file = (root / "overflowing.yaml").string();
  write_file_atomically(scene_file, scene_to_yaml(scene));
  TrainRequest r = request("diverging");
  r.scene = scene_file;
  r.settings = {{"hidden_units", "16"}, {"batch_size", "32"}, {"warmup_steps", "220"}, {"checkpoint_every", "1"},
                {"learning_rate", "1"}};
  const TrainResult result = train(r);
  EXPECT_EQ(result.status, TrainStatus::kDiverged);
  EXPECT_NE(result.message.find("nan"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("(episode 1)"), std::string::npos) << result.message;
  const LoadedPolicy kept = load_policy_file(dir("diverging") + "/policy.bin");
  EXPECT_EQ(kept.info.episode, 1);
  const auto run = nlohmann::json::parse(read_file(dir("diverging") + "/run.json"));
  EXPECT_EQ(run["status"], "diverged");
  EXPECT_EQ(run["episodes_done"], 1);
}

TEST_F(TrainerTest, BestPolicyIsTheBestEvaluated) {
  const LoadedPolicy best = load_policy_file(dir("straight") + "/best.bin");
  const auto run = nlohmann::json::parse(read_file(dir("straight") + "/run.json"));
  EXPECT_EQ(best.info.episode, run["results"]["best_eval_episode"].get<int>());
}

// --- The command line ------------------------------------------------------

using testing::CliRun;
using testing::run_cli;

class TrainCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("UAVBENCH_CLI")) GTEST_SKIP() << "UAVBENCH_CLI not set (run through ctest)";
  }
};

TEST_F(TrainCommandTest, BadInputGivesOneErrorLineAndNonZeroExit) {
  testing::TempDir dir;
  const std::string twice = dir.write("twice.yaml", "gamma: 0.9\ngamma: 0.95\n");
  for (const std::string& arguments :
       {std::string("train --agent nope --scene env1 --episodes 1 --seed 1 --out /tmp/uavbench_x"),
        std::string("train --agent sac --scene env1 --episodes 0 --seed 1 --out /tmp/uavbench_x"),
        std::string("train --agent sac --scene nowhere.yaml --episodes 1 --seed 1 --out /tmp/uavbench_x"),
        std::string("train --agent sac --scene env1 --episodes 1 --seed 1 --out /tmp/uavbench_x --set gamma=2"),
        std::string("train --agent sac --scene env1 --episodes 1 --seed 1 --out /tmp/uavbench_x --set gamma"),
        std::string("train --resume /nonexistent/run"),
        // An unsigned option would read -1 as 2^64 - 1 without a word.
        std::string("train --agent sac --scene env1 --episodes 1 --seed -1 --out /tmp/uavbench_x"),
        // A --config file that gives a setting twice (yaml-cpp would keep the first).
        std::string("train --agent sac --scene env1 --episodes 1 --seed 1 --out /tmp/uavbench_x --config ") +
            twice,
        // --out where a file is: the directory cannot be made.
        std::string("train --agent sac --scene env1 --episodes 1 --seed 1 --out /proc/self/status")}) {
    const CliRun r = run_cli(arguments);
    EXPECT_NE(r.exit_code, 0) << arguments;
    EXPECT_TRUE(r.out.empty()) << arguments << "\n" << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << arguments << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("uavbench: error: ", 0), 0u) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/uavbench_x/run.json"));
}

TEST_F(TrainCommandTest, HelpListsTheContractFlags) {
  const CliRun r = run_cli("train --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag : {"--agent", "--scene", "--episodes", "--seed", "--out", "--config", "--set", "--threads",
                           "--quiet", "--resume"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  }
}

}  // namespace
}  // namespace uavbench::rl
