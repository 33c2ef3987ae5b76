#include "uavbench/rl/locomotion_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "uavbench/core/io.hpp"
#include "uavbench/rl/training_log.hpp"

namespace uavbench::rl {

std::string locomotion_curve_csv(const std::vector<LocomotionEpisodeRow>& rows, bool goals) {
  std::string text = std::string("episode,steps,env_steps,return,terminated,") + (goals ? "goal," : "") +
                     "mean_velocity,wall_s\n";
  for (const LocomotionEpisodeRow& row : rows) {
    text += std::to_string(row.episode) + "," + std::to_string(row.steps) + "," + std::to_string(row.env_steps) + "," +
            format_double(row.episode_return) + "," + (row.terminated ? "1," : "0,");
    if (goals) text += format_double(row.goal) + ",";
    text += format_double(row.mean_velocity) + "," + format_double(row.wall_s) + "\n";
  }
  return text;
}

std::string locomotion_evals_csv(const std::vector<LocomotionEvalRow>& rows, bool goals) {
  std::string text = std::string("env_steps,episode,mean_return,std_return,min_return,max_return,mean_steps") +
                     (goals ? ",velocity_error" : "") + "\n";
  for (const LocomotionEvalRow& row : rows) {
    text += std::to_string(row.env_steps) + ',' + std::to_string(row.episode);
    for (double value : {row.mean_return, row.std_return, row.min_return, row.max_return, row.mean_steps}) {
      text += ',';
      text += format_double(value);
    }
    if (goals) {
      text += ',';
      text += format_double(row.velocity_error);
    }
    text += '\n';
  }
  return text;
}

void print_locomotion_progress(const LocomotionProgress& progress, const LocomotionHistory& history) {
  double recent = 0.0;
  const std::size_t window = std::min<std::size_t>(10, history.curve.size());
  for (std::size_t i = history.curve.size() - window; i < history.curve.size(); ++i) {
    recent += history.curve[i].episode_return;
  }
  recent /= static_cast<double>(std::max<std::size_t>(window, 1));
  const double left = static_cast<double>(progress.target_steps) - static_cast<double>(history.env_steps);
  const double eta = progress.steps_per_s > 0 ? std::max(0.0, left) / progress.steps_per_s : 0.0;
  char eval[64] = "no eval yet";
  if (!history.evals.empty()) {
    std::snprintf(eval, sizeof eval, "eval %.1f", history.evals.back().mean_return);
  }
  char text[320];
  std::snprintf(text, sizeof text,
                "train %s %s seed %llu | step %llu/%llu | episode %d | return %.1f (last %zu) | %s | %.0f steps/s | "
                "alpha %.3g | %s elapsed, ETA %s",
                progress.agent.c_str(), progress.scene.c_str(), static_cast<unsigned long long>(progress.seed),
                static_cast<unsigned long long>(history.env_steps),
                static_cast<unsigned long long>(progress.target_steps), history.episode, recent, window, eval,
                progress.steps_per_s, progress.alpha, format_duration(progress.wall_s).c_str(),
                format_duration(eta).c_str());
  std::cerr << text << std::endl;
}

}  // namespace uavbench::rl
