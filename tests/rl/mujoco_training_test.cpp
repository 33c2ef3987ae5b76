// The one training run (rl/training/trainer.hpp) on the MuJoCo tasks, counted in
// environment steps (rl/training/mujoco_scene.hpp): what it counts, what it stores
// as a terminal, resume, HER on velocity goals, bad requests.
#include "uavbench/rl/training/mujoco_scene.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/mujoco/velocity_goal.hpp"
#include "uavbench/rl/training/training_state.hpp"
#include "uavbench/rl/training/resume_check.hpp"

namespace uavbench::rl {
namespace {

using testing::TempDir;

// Small and quick: tiny networks, a short warm-up, 100-step episodes.
TrainRequest small_request(const std::string& agent, const std::string& scene, std::uint64_t steps,
                           const std::string& out) {
  TrainRequest r;
  r.agent = agent;
  r.scene = scene;
  r.steps = steps;
  r.seed = 5;
  r.seed_given = true;
  r.out_dir = out;
  r.quiet = true;
  r.settings = {{"hidden_units", "16"},        {"batch_size", "16"},           {"warmup_steps", "150"},
                {"eval_every_steps", "400"},   {"eval_episodes", "2"},         {"max_episode_steps", "100"},
                {"checkpoint_every_steps", "200"}, {"buffer_capacity", "20000"}};
  return r;
}

// Every column but wall_s.
std::string without_wall(const std::string& csv_file) {
  const CsvTable table = CsvTable::read(csv_file);
  std::string text;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    for (const std::string& column : table.columns()) {
      if (column != "wall_s") text += format_double(table.number(row, column)) + ",";
    }
    text += "\n";
  }
  return text;
}

// The replay buffer of a run's last checkpoint.
struct SavedBuffer {
  TrainingHistory history;
  std::unique_ptr<ReplayBuffer> buffer;
};
SavedBuffer saved_buffer(const std::string& dir, int observation_size, int action_size) {
  TrainingStateReader state(training_state_file(dir));
  EXPECT_EQ(state.kind(), CheckpointKind::kLocomotionState);
  state.read_identity();
  state.read_policy();
  SavedBuffer saved;
  TrainingGenerators generators;
  state.read_history(&saved.history, &generators);
  saved.buffer = std::make_unique<ReplayBuffer>(20000, observation_size, action_size);
  state.read_buffer(saved.buffer.get());
  state.finish();
  return saved;
}

TEST(MujocoTrainingTest, CountsStepsEvaluatesOnScheduleAndNeverStoresTheTimeLimitAsATerminal) {
  TempDir dir;
  const TrainResult result = train(small_request("sac", "mujoco:halfcheetah", 1000, dir.file("run")));
  ASSERT_EQ(result.status, TrainStatus::kComplete);
  EXPECT_EQ(result.steps_done, 1000u);
  EXPECT_EQ(result.episodes_done, 10);

  const CsvTable curve = CsvTable::read(dir.file("run/curve.csv"));
  ASSERT_EQ(curve.rows(), 10u);
  for (std::size_t i = 0; i < curve.rows(); ++i) {
    EXPECT_EQ(curve.number(i, "steps"), 100.0);  // HalfCheetah never ends by itself: the time limit does
    EXPECT_EQ(curve.number(i, "terminated"), 0.0);
    EXPECT_EQ(curve.number(i, "env_steps"), 100.0 * static_cast<double>(i + 1));
  }
  const CsvTable evals = CsvTable::read(dir.file("run/evals.csv"));
  ASSERT_EQ(evals.rows(), 2u);  // at 400 and 800; none added at the end
  EXPECT_EQ(evals.number(0, "env_steps"), 400.0);
  EXPECT_EQ(evals.number(1, "env_steps"), 800.0);
  EXPECT_EQ(evals.number(1, "mean_steps"), 100.0);
  EXPECT_LE(evals.number(1, "min_return"), evals.number(1, "mean_return"));
  EXPECT_GE(evals.number(1, "max_return"), evals.number(1, "mean_return"));

  const auto run = nlohmann::json::parse(read_file(dir.file("run/run.json")));
  EXPECT_EQ(run["status"], "complete");
  EXPECT_EQ(run["scene"], "mujoco:halfcheetah");
  EXPECT_EQ(run["locomotion"]["target_steps"], 1000);
  EXPECT_EQ(run["locomotion"]["steps_done"], 1000);
  EXPECT_DOUBLE_EQ(run["locomotion"]["final_eval_return"].get<double>(), evals.number(1, "mean_return"));
  EXPECT_EQ(run["locomotion"]["her_relabels"], false);
  EXPECT_EQ(run["timings"]["updates"], 1000 - 150);
  for (const char* file : {"policy.bin", "best.bin", "training_state.bin"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("run/") + file))) << file;
  }

  const SavedBuffer saved = saved_buffer(dir.file("run"), 17, 6);
  ASSERT_EQ(saved.buffer->size(), 1000);
  for (int i = 0; i < saved.buffer->size(); ++i) EXPECT_FALSE(saved.buffer->done(i)) << i;
}

TEST(MujocoTrainingTest, AFallIsATerminalForTheCritic) {
  TempDir dir;
  // Random torques throughout: the hopper falls within a few dozen steps.
  TrainRequest request = small_request("sac", "mujoco:hopper", 600, dir.file("run"));
  request.settings.push_back({"warmup_steps", "100000"});
  ASSERT_EQ(train(request).status, TrainStatus::kComplete);
  const CsvTable curve = CsvTable::read(dir.file("run/curve.csv"));
  const SavedBuffer saved = saved_buffer(dir.file("run"), 11, 3);
  int terminated = 0, stored = 0;
  for (std::size_t i = 0; i < curve.rows(); ++i) {
    const int steps = static_cast<int>(curve.number(i, "steps"));
    const bool fell = curve.number(i, "terminated") != 0.0;
    terminated += fell;
    // Only an episode's last transition can be terminal, and only if it fell.
    for (int t = 0; t < steps; ++t) {
      EXPECT_EQ(saved.buffer->done(stored + t), fell && t == steps - 1) << "episode " << i << " step " << t;
    }
    EXPECT_TRUE(fell || steps == 100) << "episode " << i << " neither fell nor reached the time limit";
    stored += steps;
  }
  EXPECT_GT(terminated, 3);
  EXPECT_EQ(stored, saved.buffer->size());
}

TEST(MujocoTrainingTest, AResumedRunEndsBitForBitAsAnUninterruptedOne) {
  TempDir dir;
  ASSERT_EQ(train(small_request("sac", "mujoco:halfcheetah", 1200, dir.file("straight"))).status,
            TrainStatus::kComplete);
  ASSERT_EQ(train(small_request("sac", "mujoco:halfcheetah", 600, dir.file("resumed"))).status, TrainStatus::kComplete);
  TrainRequest resume;
  resume.resume = true;
  resume.out_dir = dir.file("resumed");
  resume.steps = 1200;
  resume.quiet = true;
  ASSERT_EQ(train(resume).status, TrainStatus::kComplete);
  EXPECT_EQ(without_wall(dir.file("straight/curve.csv")), without_wall(dir.file("resumed/curve.csv")));
  EXPECT_EQ(read_file(dir.file("straight/evals.csv")), read_file(dir.file("resumed/evals.csv")));
  for (const char* file : {"policy.bin", "best.bin"}) {
    EXPECT_EQ(read_file(dir.file(std::string("straight/") + file), std::size_t{1} << 28),
              read_file(dir.file(std::string("resumed/") + file), std::size_t{1} << 28))
        << file;
  }
}

TEST(MujocoTrainingTest, SacherOnATaskWithoutAGoalIsSac) {
  TempDir dir;
  ASSERT_EQ(train(small_request("sac", "mujoco:hopper", 800, dir.file("sac"))).status, TrainStatus::kComplete);
  ASSERT_EQ(train(small_request("sacher", "mujoco:hopper", 800, dir.file("sacher"))).status, TrainStatus::kComplete);
  EXPECT_EQ(without_wall(dir.file("sac/curve.csv")), without_wall(dir.file("sacher/curve.csv")));
  EXPECT_EQ(read_file(dir.file("sac/evals.csv")), read_file(dir.file("sacher/evals.csv")));
  const auto run = nlohmann::json::parse(read_file(dir.file("sacher/run.json")));
  EXPECT_EQ(run["config"]["her"], "episode");
  EXPECT_EQ(run["locomotion"]["her_relabels"], false);
}

// SB3's "auto" target entropy, -dim(A): -3 for Hopper's three actuators and
// -6 for HalfCheetah's six, not the UAV's -1; a value given is kept.
TEST(MujocoTrainingTest, SacAimsAtMinusTheTasksActionDimensionUnlessTold) {
  TempDir dir;
  const auto target_entropy = [&](const TrainRequest& request) {
    EXPECT_EQ(train(request).status, TrainStatus::kComplete);
    return nlohmann::json::parse(read_file(request.out_dir + "/run.json"))["config"]["target_entropy"];
  };
  EXPECT_EQ(target_entropy(small_request("sac", "mujoco:hopper", 200, dir.file("hopper"))), "-3");
  EXPECT_EQ(target_entropy(small_request("sacher", "mujoco:halfcheetah-velocity", 200, dir.file("cheetah"))), "-6");
  TrainRequest told = small_request("sac", "mujoco:hopper", 200, dir.file("told"));
  told.settings.emplace_back("target_entropy", "-1.5");
  EXPECT_EQ(target_entropy(told), "-1.5");
  // An agent without a temperature has nothing to set.
  ASSERT_EQ(train(small_request("ddpg", "mujoco:hopper", 200, dir.file("ddpg"))).status, TrainStatus::kComplete);
  EXPECT_FALSE(nlohmann::json::parse(read_file(dir.file("ddpg/run.json")))["config"].contains("target_entropy"));
}

TEST(MujocoTrainingTest, VelocityGoalsAreDrawnPerEpisodeSeenByThePolicyAndRelabelled) {
  TempDir dir;
  ASSERT_EQ(train(small_request("sacher", "mujoco:hopper-velocity", 800, dir.file("run"))).status,
            TrainStatus::kComplete);
  const mujoco::VelocityGoalRange range = mujoco::velocity_goal_range("hopper");
  const CsvTable curve = CsvTable::read(dir.file("run/curve.csv"));
  ASSERT_GT(curve.rows(), 2u);
  EXPECT_NE(curve.number(0, "goal"), curve.number(1, "goal"));
  std::size_t steps = 0;
  for (std::size_t i = 0; i < curve.rows(); ++i) {
    EXPECT_GE(curve.number(i, "goal"), range.low);
    EXPECT_LE(curve.number(i, "goal"), range.high);
    steps += static_cast<std::size_t>(curve.number(i, "steps"));
  }
  const CsvTable evals = CsvTable::read(dir.file("run/evals.csv"));
  ASSERT_EQ(evals.rows(), 2u);
  EXPECT_GE(evals.number(0, "velocity_error"), 0.0);
  const auto run = nlohmann::json::parse(read_file(dir.file("run/run.json")));
  EXPECT_EQ(run["locomotion"]["her_relabels"], true);
  // The policy sees the target velocity: one input more than the task's 11.
  const SavedBuffer saved = saved_buffer(dir.file("run"), 12, 3);
  EXPECT_EQ(saved.buffer->size(), static_cast<int>(steps) * 5);  // each step and m = 4 relabelled copies
  // The first stored transition carries its episode's goal.
  EXPECT_FLOAT_EQ(saved.buffer->observation(0)[11], static_cast<float>(curve.number(0, "goal")));
}

TEST(MujocoTrainingTest, BadRequestsAreOneLineErrorsBeforeAnyWork) {
  TempDir dir;
  TrainRequest no_steps = small_request("sac", "mujoco:hopper", 0, dir.file("a"));
  EXPECT_THROW(train(no_steps), InputError);
  TrainRequest episodes = small_request("sac", "mujoco:hopper", 100, dir.file("b"));
  episodes.episodes = 10;
  EXPECT_THROW(train(episodes), InputError);
  try {
    train(small_request("sac", "mujoco:swimmer", 100, dir.file("c")));
    FAIL() << "an unknown task trained";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mujoco:hopper"), std::string::npos) << e.what();
  }
  TrainRequest uav_steps;
  uav_steps.agent = "sac";
  uav_steps.scene = "env1";
  uav_steps.steps = 100;
  uav_steps.episodes = 2;
  uav_steps.out_dir = dir.file("d");
  EXPECT_THROW(train(uav_steps), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("a")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("c")));
}

}  // namespace
}  // namespace uavbench::rl
