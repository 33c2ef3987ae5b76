#include "uavbench/rl/training/training_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "uavbench/core/cell_columns.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/rl/training/csv_table.hpp"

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

namespace {

std::string flag(bool value) { return value ? "1" : "0"; }

}  // namespace

std::string curve_csv(const std::vector<CurveRow>& rows, const TableColumns& columns) {
  std::vector<CsvColumn<CurveRow>> table;
  const auto add = [&table](const char* name, std::string (*cell)(const CurveRow&)) { table.push_back({name, cell}); };
  add(CurveColumns::kEpisode, [](const CurveRow& row) { return std::to_string(row.episode); });
  add(CurveColumns::kSteps, [](const CurveRow& row) { return std::to_string(row.steps); });
  if (columns.counted_in_steps) {
    using C = LocomotionCurveColumns;
    add(C::kEnvSteps, [](const CurveRow& row) { return std::to_string(row.env_steps); });
    add(C::kReturn, [](const CurveRow& row) { return format_double(row.episode_return); });
    add(C::kTerminated, [](const CurveRow& row) { return flag(row.terminated); });
    if (columns.goal) add(C::kGoal, [](const CurveRow& row) { return format_double(row.goal); });
    if (columns.mean_velocity) add(C::kMeanVelocity, [](const CurveRow& row) { return format_double(row.mean_velocity); });
  } else {
    using C = CurveColumns;
    add(C::kReturn, [](const CurveRow& row) { return format_double(row.episode_return); });
    add(C::kSuccess, [](const CurveRow& row) { return flag(row.success); });
    add(C::kCollided, [](const CurveRow& row) { return flag(row.collided); });
    // A last column tells the episodes started elsewhere from those flown
    // from the scene's start (the ones comparable with the paper's).
    if (columns.random_start) add(C::kRandomStart, [](const CurveRow& row) { return flag(row.random_start); });
  }
  add(CurveColumns::kWallS, [](const CurveRow& row) { return format_double(row.wall_s); });
  return csv_table(table, rows);
}

std::string evals_csv(const std::vector<EvalRow>& rows, const TableColumns& columns) {
  std::vector<CsvColumn<EvalRow>> table;
  const auto add = [&table](const char* name, std::string (*cell)(const EvalRow&)) { table.push_back({name, cell}); };
  if (columns.counted_in_steps) {
    using C = LocomotionEvalsColumns;
    add(C::kEnvSteps, [](const EvalRow& row) { return std::to_string(row.env_steps); });
    add(C::kEpisode, [](const EvalRow& row) { return std::to_string(row.episode); });
    add(C::kMeanReturn, [](const EvalRow& row) { return format_double(row.episode_return); });
    add(C::kStdReturn, [](const EvalRow& row) { return format_double(row.std_return); });
    add(C::kMinReturn, [](const EvalRow& row) { return format_double(row.min_return); });
    add(C::kMaxReturn, [](const EvalRow& row) { return format_double(row.max_return); });
    add(C::kMeanSteps, [](const EvalRow& row) { return format_double(row.mean_steps); });
    if (columns.goal) add(C::kVelocityError, [](const EvalRow& row) { return format_double(row.velocity_error); });
  } else {
    using C = EvalsColumns;
    add(C::kEpisode, [](const EvalRow& row) { return std::to_string(row.episode); });
    add(C::kReturn, [](const EvalRow& row) { return format_double(row.episode_return); });
    add(C::kSuccess, [](const EvalRow& row) { return flag(row.success); });
    add(C::kSteps, [](const EvalRow& row) { return std::to_string(row.steps); });
    add(C::kCollided, [](const EvalRow& row) { return row.collided ? flag(*row.collided) : std::string(); });
  }
  return csv_table(table, rows);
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
  using C = LossesColumns;
  // NaN (not measured) is blank.
  const auto field = [](double value) { return std::isnan(value) ? std::string() : format_double(value); };
  return csv_table<LossRow>({{C::kEpisode, [](const LossRow& row) { return std::to_string(row.episode); }},
                             {C::kUpdates, [](const LossRow& row) { return std::to_string(row.updates); }},
                             {C::kCriticLoss, [field](const LossRow& row) { return field(row.critic); }},
                             {C::kActorLoss, [field](const LossRow& row) { return field(row.actor); }},
                             {C::kAlpha, [field](const LossRow& row) { return field(row.alpha); }},
                             {C::kQ, [field](const LossRow& row) { return field(row.q); }},
                             {C::kCloned, [field](const LossRow& row) { return field(row.cloned); }}},
                            rows);
}

namespace {

// Counted in episodes: the share of the last 100 that landed, and whether the last evaluation did.
std::string episode_progress(const ProgressLine& line, const TrainingHistory& history) {
  const std::vector<CurveRow>& curve = history.curve;
  int recent_successes = 0;
  const std::size_t window = std::min<std::size_t>(100, curve.size());
  for (std::size_t i = curve.size() - window; i < curve.size(); ++i) recent_successes += curve[i].success;
  const double eta = line.per_s > 0 ? (static_cast<double>(line.target) - history.episode) / line.per_s : 0.0;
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
                static_cast<int>(line.target), curve.back().episode_return,
                100.0 * recent_successes / std::max<std::size_t>(window, 1), window,
                history.evals.empty() ? "no eval yet"
                                      : (std::string("eval ") + (history.evals.back().success ? "lands" : "misses")).c_str(),
                curriculum.c_str(), static_cast<double>(history.env_steps) / std::max(1e-9, line.wall_s), line.alpha,
                format_duration(line.wall_s).c_str(), format_duration(eta).c_str());
  return text;
}

// Counted in steps: the mean return of the last 10 episodes and the last evaluation's.
std::string step_progress(const ProgressLine& line, const TrainingHistory& history) {
  double recent = 0.0;
  const std::size_t window = std::min<std::size_t>(10, history.curve.size());
  for (std::size_t i = history.curve.size() - window; i < history.curve.size(); ++i) {
    recent += history.curve[i].episode_return;
  }
  recent /= static_cast<double>(std::max<std::size_t>(window, 1));
  const double left = static_cast<double>(line.target) - static_cast<double>(history.env_steps);
  const double eta = line.per_s > 0 ? std::max(0.0, left) / line.per_s : 0.0;
  char eval[64] = "no eval yet";
  if (!history.evals.empty()) std::snprintf(eval, sizeof eval, "eval %.1f", history.evals.back().episode_return);
  char text[320];
  std::snprintf(text, sizeof text,
                "train %s %s seed %llu | step %llu/%llu | episode %d | return %.1f (last %zu) | %s | %.0f steps/s | "
                "alpha %.3g | %s elapsed, ETA %s",
                line.agent.c_str(), line.scene.c_str(), static_cast<unsigned long long>(line.seed),
                static_cast<unsigned long long>(history.env_steps), static_cast<unsigned long long>(line.target),
                history.episode, recent, window, eval, line.per_s, line.alpha, format_duration(line.wall_s).c_str(),
                format_duration(eta).c_str());
  return text;
}

}  // namespace

void print_progress(const ProgressLine& line, const TrainingHistory& history, bool counted_in_steps) {
  std::cerr << (counted_in_steps ? step_progress(line, history) : episode_progress(line, history)) << std::endl;
}

}  // namespace uavbench::rl
