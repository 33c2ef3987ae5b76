#pragma once

// Published numbers the MuJoCo section of a report puts beside ours
// (docs/mujoco.md, "In suites and reports").

#include <optional>
#include <string>

namespace uavbench::report {

// The Stable-Baselines3 zoo's trained agents at 1 M environment steps
// (DLR-RM/rl-baselines3-zoo, benchmark.md: the mean episode return of the
// deterministic policy of one run over about 150,000 evaluation steps), on
// Gymnasium's -v3 tasks; ours follow -v4, whose dynamics and rewards are
// -v3's on another MuJoCo binding.
struct ZooAnchor {
  double sac;
  double td3;
};

// `task`: hopper, walker2d, halfcheetah, ant.
inline std::optional<ZooAnchor> zoo_anchor(const std::string& task) {
  if (task == "ant") return ZooAnchor{4615.791, 5813.274};
  if (task == "halfcheetah") return ZooAnchor{9535.451, 9655.666};
  if (task == "hopper") return ZooAnchor{2325.547, 3606.390};
  if (task == "walker2d") return ZooAnchor{3863.203, 4717.823};
  return std::nullopt;
}

inline constexpr double kZooSteps = 1e6;

// The SACHER paper's Table III, its learning time in hours on the MuJoCo
// tasks: -v2, 10,000 episodes of up to 1,000 steps per run, Python 3.6 on an
// Intel Core i9-10900X (Section IV). `agent`: sac, ddpg, sacher.
inline std::optional<double> paper_locomotion_hours(const std::string& agent, const std::string& task) {
  struct Row {
    double ant, walker2d, hopper, halfcheetah;
  };
  std::optional<Row> row;
  if (agent == "sac") row = Row{6.22, 4.81, 5.08, 4.63};
  if (agent == "ddpg") row = Row{7.54, 5.61, 6.12, 5.59};
  if (agent == "sacher") row = Row{6.11, 4.75, 5.05, 4.53};
  if (!row) return std::nullopt;
  if (task == "ant") return row->ant;
  if (task == "walker2d") return row->walker2d;
  if (task == "hopper") return row->hopper;
  if (task == "halfcheetah") return row->halfcheetah;
  return std::nullopt;
}

}  // namespace uavbench::report
