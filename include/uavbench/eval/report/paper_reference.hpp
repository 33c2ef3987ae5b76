#pragma once

#include <optional>
#include <string>

namespace uavbench::report {

// What the SACHER paper reports for its learners (Section IV and Table III),
// so that a report can put our measurements beside them. Only the paper's
// own scenes and agents have entries.
struct PaperLearningResult {
  int training_successes;        // successful episodes out of 2000
  double learning_time_h;        // Table III
  std::optional<double> final_return;  // "R ≈ −29" / "≈ −31": SACHER only
};

inline std::optional<PaperLearningResult> paper_learning_result(const std::string& agent, const std::string& scene) {
  if (scene == "env1") {
    if (agent == "sac") return PaperLearningResult{32, 1.85, std::nullopt};
    if (agent == "ddpg") return PaperLearningResult{15, 2.59, std::nullopt};
    if (agent == "sacher") return PaperLearningResult{667, 1.71, -29.0};
  }
  if (scene == "env2") {
    if (agent == "sac") return PaperLearningResult{33, 1.93, std::nullopt};
    if (agent == "ddpg") return PaperLearningResult{13, 2.80, std::nullopt};
    if (agent == "sacher") return PaperLearningResult{568, 1.91, -31.0};
  }
  return std::nullopt;
}

}  // namespace uavbench::report
