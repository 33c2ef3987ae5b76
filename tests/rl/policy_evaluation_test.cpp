// The one evaluation of the step-budget loop and `uavbench eval` on a
// task (rl/training/policy_evaluation.hpp), on a line task small enough to work out
// by hand: its numbers are the ones evals.csv and summary.json carry.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/rl/training/policy_evaluation.hpp"

namespace uavbench::rl {
namespace {

// x' = x + a from x = the reset seed's last digit; the velocity a is the
// achieved goal and the reward -|a - v*|; the episode ends by the task once
// x passes 3, else by a time limit of 4 steps. Info: x.
class LineTask final : public Environment, public GoalEnvironment {
 public:
  int observation_size() const override { return 2; }
  int action_size() const override { return 1; }
  void reset(std::uint64_t seed, float* observation) override {
    x_ = static_cast<double>(seed % 10);
    starts.push_back(x_);
    steps_ = 0;
    observe(&x_, &goal_, observation);
  }
  EnvironmentStep step(const float* action, float* observation, double* info) override {
    velocity_ = action[0];
    x_ += velocity_;
    ++steps_;
    info[0] = x_;
    observe(&x_, &goal_, observation);
    const bool terminated = x_ > 3.0;
    return {-std::abs(velocity_ - goal_), terminated, !terminated && steps_ == 4};
  }
  std::vector<std::string> info_names() const override { return {"x"}; }
  GoalEnvironment* goals() override { return this; }
  const GoalEnvironment* goals() const override { return this; }

  int goal_size() const override { return 1; }
  int state_size() const override { return 1; }
  void observe(const double* state, const double* goal, float* observation) const override {
    observation[0] = static_cast<float>(state[0]);
    observation[1] = static_cast<float>(goal[0]);
  }
  void current_state(double* state) const override { state[0] = x_; }
  void achieved_goal(double* goal) const override { goal[0] = velocity_; }
  void desired_goal(double* goal) const override { goal[0] = goal_; }
  void set_desired_goal(const double* goal, float* observation) override {
    goal_ = goal[0];
    observe(&x_, &goal_, observation);
  }
  bool start_achieves_goal() const override { return false; }
  double compute_reward(const double* achieved, const double* desired, const double*) const override {
    return -std::abs(achieved[0] - desired[0]);
  }
  bool compute_terminated(const double*, const double*, const double* info) const override { return info[0] > 3.0; }
  std::vector<double> starts;  // of every reset

 private:
  double x_ = 0.0, goal_ = 0.0, velocity_ = 0.0;
  int steps_ = 0;
};

// Always the velocity 0.5, whatever it sees; it records the goals it was shown.
class HalfSpeed final : public Agent {
 public:
  void act(const float* observation, bool deterministic, float* action) override {
    EXPECT_TRUE(deterministic);
    goals_seen.push_back(observation[1]);
    action[0] = 0.5f;
  }
  UpdateLosses update(const Batch&) override { return {}; }
  int batch_size() const override { return 1; }
  void save_state(BinaryWriter&) const override {}
  void load_state(BinaryReader&) override {}
  std::vector<float> goals_seen;

 protected:
  void DoSetup(const AgentContext&) override {}
};

constexpr double kExact = 0.0;  // every number below is a sum of halves and quarters

TEST(PolicyEvaluationTest, GoalsSpreadEvenlyOverTheRange) {
  const auto goals = spread_goals(0.0, 2.0, 4);
  ASSERT_EQ(goals.size(), 4u);
  EXPECT_EQ(goals[0][0], 0.25);
  EXPECT_EQ(goals[3][0], 1.75);
}

TEST(PolicyEvaluationTest, EachEpisodeFliesTowardsItsPlannedGoalAndTheRowSumsThem) {
  LineTask task;
  HalfSpeed agent;
  EvaluationPlan plan;
  plan.run_seed = 3;
  plan.episodes = 2;
  plan.goals = {{0.5}, {1.5}};
  const PolicyEvaluation evaluation = evaluate_policy(agent, task, plan);
  ASSERT_EQ(evaluation.episodes.size(), 2u);
  for (std::size_t i = 0; i < agent.goals_seen.size(); ++i) {
    EXPECT_EQ(agent.goals_seen[i], i < static_cast<std::size_t>(evaluation.episodes[0].steps) ? 0.5f : 1.5f);
  }
  // On target, the first episode pays nothing; the second pays -1 a step.
  const EvaluationEpisode& first = evaluation.episodes[0];
  const EvaluationEpisode& second = evaluation.episodes[1];
  EXPECT_EQ(first.episode_return, -0.0);
  EXPECT_NEAR(first.goal_error, 0.0, kExact);
  EXPECT_NEAR(second.goal_error, 1.0, kExact);
  EXPECT_EQ(second.episode_return, -second.steps);
  // x over the steps: start + 0.5 t for t = 1..steps, averaged.
  ASSERT_EQ(task.starts.size(), 2u);
  EXPECT_NEAR(first.mean_info[0], task.starts[0] + 0.25 * (first.steps + 1), kExact);
  EXPECT_NEAR(evaluation.row.episode_return, (first.episode_return + second.episode_return) / 2, kExact);
  EXPECT_NEAR(evaluation.row.std_return, std::abs(first.episode_return - second.episode_return) / 2, kExact);
  EXPECT_EQ(evaluation.row.min_return, second.episode_return);
  EXPECT_EQ(evaluation.row.max_return, first.episode_return);
  const double steps = first.steps + second.steps;
  EXPECT_NEAR(evaluation.row.velocity_error, second.steps / steps, kExact);  // 1 on the second's steps only
  EXPECT_NEAR(evaluation.row.mean_steps, steps / 2, kExact);
}

TEST(PolicyEvaluationTest, TheTaskEndsAnEpisodeApartFromTheTimeLimit) {
  LineTask task;
  HalfSpeed agent;
  EvaluationPlan plan;
  plan.episodes = 10;  // resets from derive_seed(0, ...) + k: starts that differ from one episode to the next
  const PolicyEvaluation evaluation = evaluate_policy(agent, task, plan);
  ASSERT_EQ(task.starts.size(), 10u);
  for (const EvaluationEpisode& e : evaluation.episodes) {
    // Half steps from the start: the task ends the episode at the first x above 3, the time limit after 4.
    const double start = task.starts[static_cast<std::size_t>(e.index)];
    const int to_pass = static_cast<int>(std::floor((3.0 - start) / 0.5)) + 1;
    EXPECT_EQ(e.steps, std::min(4, std::max(1, to_pass))) << "episode " << e.index;
    EXPECT_EQ(e.terminated, std::max(1, to_pass) <= 4) << "episode " << e.index;
    EXPECT_TRUE(std::isnan(e.goal_error));  // no planned goals
  }
  EXPECT_TRUE(std::isnan(evaluation.row.velocity_error));
}

TEST(PolicyEvaluationTest, RefusesAnEvaluationWithoutEpisodes) {
  LineTask task;
  HalfSpeed agent;
  EvaluationPlan plan;
  plan.episodes = 0;
  EXPECT_THROW(evaluate_policy(agent, task, plan), InputError);
}

}  // namespace
}  // namespace uavbench::rl
