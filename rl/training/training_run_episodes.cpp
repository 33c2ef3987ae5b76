#include "training_run.hpp"

// TrainingRun (training_run.hpp): one episode (Algorithm 1, lines 5-18),
// the updates it earns and the evaluations, on any environment behind the
// interface; a flyable scene's own parts are in training_run_flights.cpp.

namespace uavbench::rl {

void TrainingRun::begin_episode() {
  episode_ = Episode{};
  const auto episode = static_cast<std::uint64_t>(history_.episode);
  environment_->reset(derive_seed(identity_.seed, RandomStream::kEpisodeStarts) + episode, observation_.data());
  GoalEnvironment* goals = environment_->goals();
  CurveRow& row = episode_.row;
  // A task whose reset draws no goal gets one per episode from its own seed.
  if (goals && goals->draw_training_goal(derive_seed(identity_.seed, RandomStream::kVelocityGoals) + episode,
                                         goal_.data())) {
    goals->set_desired_goal(goal_.data(), observation_.data());
    row.goal = goal_[0];
  }
  if (task_) start_flight();
  row.episode = history_.episode + 1;
  row.episode_return += environment_->start_reward();  // the paper's R counts r(s_0, g) too
  if (goals) episode_.goals = GoalEpisode::start(*environment_);
}

// One step of the episode in flight (Algorithm 1, lines 6-8), stored; true
// when it ended the episode.
bool TrainingRun::step_and_store() {
  if (history_.env_steps < static_cast<std::uint64_t>(config_.warmup_steps)) {
    random_actions(action_.data(), action_size());  // warm-up: uniformly random actions
    ++episode_.warmup_steps;
  } else {
    agent_->act(observation_.data(), /*deterministic=*/false, action_.data());  // a_t ~ pi(.|s_t, g)
  }
  const auto start = Clock::now();
  const EnvironmentStep step = environment_->step(action_.data(), next_observation_.data(), info_.data());
  history_.env_s += seconds_since(start);
  ++history_.env_steps;
  if (environment_->goals()) episode_.goals.add_step(*environment_, action_.data(), info_.data());
  // Relabelled, the episode is stored at its end, when hindsight goals can
  // be drawn from it. A time limit is not a terminal: the target bootstraps from s'.
  if (!relabels()) {
    buffer_->add(observation_.data(), action_.data(), static_cast<float>(step.reward), next_observation_.data(),
                 step.terminated);
  }
  CurveRow& row = episode_.row;
  row.episode_return += step.reward;
  ++row.steps;
  if (velocity_info_ >= 0) episode_.velocity_sum += info_[static_cast<std::size_t>(velocity_info_)];
  if (task_) {
    row.collided = row.collided || info_[UavTask::kInfoCollision] != 0.0;
    row.success = info_[UavTask::kInfoSuccess] != 0.0;
  }
  observation_.swap(next_observation_);
  if (!step.terminated && !step.truncated) return false;
  end_episode(step.terminated);
  return true;
}

void TrainingRun::end_episode(bool terminated) {
  CurveRow& row = episode_.row;
  const bool trained_landing = row.success;
  // Store with the original goal and m hindsight goals (lines 10-18).
  if (relabels()) relabeller_->store(episode_.goals, generators_.her, buffer_.get());
  row.terminated = terminated;
  row.env_steps = history_.env_steps;
  if (velocity_info_ >= 0) row.mean_velocity = episode_.velocity_sum / std::max(1, row.steps);
  if (task_) end_flight(UavTask::episode_record(episode_.goals), row, trained_landing);
  row.wall_s = wall_s();
  history_.curve.push_back(row);
  ++history_.episode;
  // Updated after every episode: as many gradient steps as environment
  // steps, warm-up steps excepted.
  episode_.updates = row.steps - episode_.warmup_steps;
}

// Lines 19-24 draw from the replay buffer, or with demonstrations from both buffers.
void TrainingRun::sample_batch() {
  if (demonstration_buffer_) {
    demonstration_buffer_->sample(*buffer_, generators_.replay, &batch_);
  } else {
    buffer_->sample(generators_.replay, &batch_);
  }
}

void TrainingRun::record_updates(int count, double seconds, const LossAverager& losses) {
  history_.updates += static_cast<std::uint64_t>(count);
  history_.update_s += seconds;
  // losses.csv has a row per episode's updates; updated after every step, none.
  if (loop_.train_freq == LoopDefaults::Unit::kEpisode) history_.losses.push_back(losses.row(history_.episode));
}

// A flyable scene flies one deterministic path from its start
// (training_run_flights.cpp); any other environment is evaluated over
// eval_episodes episodes from their own starts (policy_evaluation.hpp).
void TrainingRun::evaluate() {
  if (task_) {
    evaluate_flight();
    return;
  }
  EvaluationPlan plan;
  plan.run_seed = identity_.seed;
  plan.episodes = config_.eval_episodes;
  if (const GoalEnvironment* goals = evaluation_environment_->goals()) plan.goals = goals->evaluation_goals(plan.episodes);
  EvalRow row = evaluate_policy(*agent_, *evaluation_environment_, plan).row;
  row.env_steps = history_.env_steps;
  row.episode = history_.episode;
  record_evaluation(row);
}

// best.bin is the policy of the best evaluation so far.
void TrainingRun::record_evaluation(const EvalRow& row) {
  history_.evals.push_back(row);
  if (row.episode_return <= history_.best_return) return;
  history_.best_return = row.episode_return;
  history_.best_episode = history_.episode;
  history_.best_env_steps = history_.env_steps;
  save_policy_file(file(kTrainBestFile), policy_info(), *agent_);
}

bool TrainingRun::checkpoint_due() const {
  if (!counted_in_steps()) return history_.episode % config_.checkpoint_every == 0;
  return history_.env_steps >= checkpoint_steps_ + static_cast<std::uint64_t>(config_.checkpoint_every);
}

TableColumns TrainingRun::table_columns() const {
  TableColumns columns;
  columns.counted_in_steps = counted_in_steps();
  columns.random_start = has_random_starts();
  columns.goal = draws_goals_;
  columns.mean_velocity = velocity_info_ >= 0;
  return columns;
}

}  // namespace uavbench::rl
