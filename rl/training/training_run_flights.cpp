#include "training_run.hpp"

// TrainingRun (training_run.hpp): what a run on a flyable (UAV) scene does
// beyond the loop's episode: starts elsewhere than the scene's start
// (exploring starts, starts on a demonstration), the scores of an episode
// taken on the scene's own square and cylinders when it trains with
// margins, the curriculum's and DAgger's bookkeeping, and the evaluation:
// one deterministic flight from the scene's start, which is also an answer.

namespace uavbench::rl {

// Resets the environment to the episode's own start and goal; with
// exploring starts, also draws the random start that replaces that start
// (the goal stays the one just drawn, so that a scene's goal range is kept).
std::optional<UavState> TrainingRun::reset_for_episode(int episode) {
  UavEnvironment& env = task_->uav();
  env.reset(derive_seed(identity_.seed, RandomStream::kEpisodeStarts) + static_cast<std::uint64_t>(episode));
  return draw_exploring_start(env.scene(), env.collision_world(), env.goal(), config_.exploring_starts,
                              derive_seed(identity_.seed, RandomStream::kExploringStarts), episode);
}

// After the loop's reset to the episode's start (the same one
// reset_for_episode() gives): an exploring start, or a start on the
// demonstration (its state towards the goal the demonstration flew to),
// replaces it.
void TrainingRun::start_flight() {
  UavEnvironment& env = task_->uav();
  const std::optional<UavState> explore =
      draw_exploring_start(env.scene(), env.collision_world(), env.goal(), config_.exploring_starts,
                           derive_seed(identity_.seed, RandomStream::kExploringStarts), history_.episode);
  const std::optional<DemonstrationStart> demonstration_start = this->demonstration_start(history_.episode);
  UavState start = explore ? env.reset_to(*explore, env.goal()) : env.state();
  if (demonstration_start) {
    const EpisodeRecord& demo = demonstrations_[static_cast<std::size_t>(demonstration_start->demonstration)].episode;
    const UavState on_line = demo.states[static_cast<std::size_t>(demonstration_start->state)];
    const double share = jitter_share(on_line, demo.goal, config_.demo_start_jitter_ramp);
    start = env.reset_to(jitter_start(env.scene(), env.collision_world(), demo.goal, on_line,
                                      share * config_.demo_start_jitter, share * config_.demo_start_heading_jitter,
                                      derive_seed(identity_.seed, RandomStream::kDemonstrationStartJitter),
                                      history_.episode),
                         demo.goal);
  }
  if (explore || demonstration_start) {
    std::vector<double> state(UavState::kSize), goal(Goal::kSize);
    task_->current_state(state.data());
    task_->desired_goal(goal.data());
    task_->observe(state.data(), goal.data(), observation_.data());
  }
  episode_.explore = explore;
  episode_.demonstration_start = demonstration_start;
  episode_.row.random_start = explore.has_value() || demonstration_start.has_value();
  episode_.row.collided = env.collision_world().collides(start);
}

void TrainingRun::end_flight(const EpisodeRecord& record, CurveRow& row, bool trained_landing) {
  // With a landing margin, the episode lands by the scene's own square: the
  // one every score uses, which it may have crossed before the smaller one.
  if (config_.landing_margin > 0.0) {
    const LandingSquare& square = eval_scene_->scene().landing;
    row.success = std::any_of(record.states.begin(), record.states.end(),
                              [&](const UavState& s) { return in_landing_square(square, s, record.goal); });
  }
  // With an obstacle margin, a collision is one with the scene's own cylinders.
  if (config_.obstacle_margin > 0.0) {
    auto& world = eval_scene_->collision_world();
    row.collided = std::any_of(record.states.begin(), record.states.end(),
                               [&](const UavState& s) { return world.collides(s); });
  }
  // Landings move the curriculum, clean or not: NLopt's path grazes a
  // cylinder by millimetres, and from such states a sampled policy rarely
  // passes clean; the collision penalty teaches clearance, the curriculum
  // only has to teach the way to the landing square.
  if (episode_.demonstration_start) curriculum_->record(episode_.demonstration_start->curriculum_index, trained_landing);
  if (curriculum_ && !row.random_start) curriculum_->record_from_scene_start(trained_landing);
  ask_teacher(record, row);
}

void TrainingRun::evaluate_flight() {
  const PolicyRollout rollout = rollout_policy(*agent_, task_->normalizer(), task_->scaling(), *eval_scene_);
  EvalRow row{history_.episode, rollout.total_return, rollout.success, rollout.steps, rollout.collided};
  row.env_steps = history_.env_steps;
  // A standard deterministic path flips between landing and missing from one
  // evaluation to the next, so the best one evaluated is kept apart.
  record_evaluation(row);
}

}  // namespace uavbench::rl
