#include "uavbench/rl/training_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "uavbench/core/io.hpp"

namespace uavbench::rl {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

int TrainingHistory::training_successes() const {
  int successes = 0;
  for (const CurveRow& row : curve) successes += row.success ? 1 : 0;
  return successes;
}

int TrainingHistory::evaluations_landed(std::size_t count) const {
  int landed = 0;
  for (std::size_t i = evals.size() > count ? evals.size() - count : 0; i < evals.size(); ++i) {
    landed += evals[i].success ? 1 : 0;
  }
  return landed;
}

std::string curve_csv(const std::vector<CurveRow>& rows, bool explores) {
  // With exploring starts, a last column tells their episodes from those
  // flown from the scene's start (the ones comparable with the paper's).
  std::string curve = std::string("episode,steps,return,success,collided,") + (explores ? "random_start," : "") + "wall_s\n";
  for (const CurveRow& row : rows) {
    curve += std::to_string(row.episode) + "," + std::to_string(row.steps) + "," + format_double(row.episode_return) +
             "," + (row.success ? "1" : "0") + "," + (row.collided ? "1" : "0") + ",";
    if (explores) curve += row.random_start ? "1," : "0,";
    curve += format_double(row.wall_s) + "\n";
  }
  return curve;
}

std::string evals_csv(const std::vector<EvalRow>& rows) {
  std::string evals = "episode,return,success,steps,collided\n";
  for (const EvalRow& row : rows) {
    evals += std::to_string(row.episode) + "," + format_double(row.episode_return) + "," + (row.success ? "1" : "0") +
             "," + std::to_string(row.steps) + "," + (row.collided ? (*row.collided ? "1" : "0") : "") + "\n";
  }
  return evals;
}

void LossAverager::add(const UpdateLosses& losses) {
  ++updates_;
  critic_ += losses.critic;
  alpha_ = losses.alpha;
  if (!losses.actor_step) return;
  ++actor_steps_;
  actor_ += losses.actor;
  q_ += losses.q;
  cloned_ += losses.cloned;
}

LossRow LossAverager::row(int episode) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto mean = [nan](double sum, int count) { return count > 0 ? sum / count : nan; };
  return {episode,          updates_, mean(critic_, updates_), mean(actor_, actor_steps_), updates_ > 0 ? alpha_ : nan,
          mean(q_, actor_steps_), mean(cloned_, actor_steps_)};
}

std::string losses_csv(const std::vector<LossRow>& rows) {
  const auto field = [](double value) { return std::isnan(value) ? std::string() : format_double(value); };
  std::string losses = "episode,updates,critic_loss,actor_loss,alpha,q,cloned\n";
  for (const LossRow& row : rows) {
    losses += std::to_string(row.episode) + "," + std::to_string(row.updates) + "," + field(row.critic) + "," +
              field(row.actor) + "," + field(row.alpha) + "," + field(row.q) + "," + field(row.cloned) + "\n";
  }
  return losses;
}

void print_progress(const ProgressLine& line, const TrainingHistory& history) {
  const std::vector<CurveRow>& curve = history.curve;
  int recent_successes = 0;
  const std::size_t window = std::min<std::size_t>(100, curve.size());
  for (std::size_t i = curve.size() - window; i < curve.size(); ++i) recent_successes += curve[i].success;
  const double eta = line.episodes_per_s > 0 ? (line.target_episodes - history.episode) / line.episodes_per_s : 0.0;
  std::string curriculum;
  if (line.curriculum_states > 0) {
    // The start moves back towards the scene's (state 0) as the curriculum goes on.
    curriculum = line.curriculum_start > 0 ? "curriculum starts " + std::to_string(line.curriculum_start) +
                                                 " states into the demonstration (of " +
                                                 std::to_string(line.curriculum_states) + ") | "
                                           : "curriculum over | ";
  }
  char text[400];
  std::snprintf(text, sizeof text,
                "train %s %s seed %llu | episode %d/%d | return %.2f | success %.0f%% (last %zu) | %s | %s"
                "%.0f steps/s | alpha %.3g | %s elapsed, ETA %s",
                line.agent.c_str(), line.scene.c_str(), static_cast<unsigned long long>(line.seed), history.episode,
                line.target_episodes, curve.back().episode_return,
                100.0 * recent_successes / std::max<std::size_t>(window, 1), window,
                history.evals.empty() ? "no eval yet"
                                      : (std::string("eval ") + (history.evals.back().success ? "lands" : "misses")).c_str(),
                curriculum.c_str(),
                static_cast<double>(history.total_steps) / std::max(1e-9, line.wall_s), line.alpha,
                format_duration(line.wall_s).c_str(), format_duration(eta).c_str());
  std::cerr << text << std::endl;
}

}  // namespace uavbench::rl
