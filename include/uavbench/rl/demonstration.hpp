#pragma once

#include <string>
#include <vector>

#include "uavbench/env/path.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/uav_task.hpp"
#include "uavbench/rl/observation_normalizer.hpp"

namespace uavbench::rl {

// Where a demonstration comes from, as `--demonstrations SPEC` names it:
//   planner:NAME[:SECONDS][:KEY=VALUE]...
//                            a planner run on the training scene before the
//                            first episode, with its settings changed by
//                            each KEY=VALUE (e.g. clearance_margin=0.2); the
//                            CLI or the suite runs it: rl never sees a
//                            planner, only its Path
//   FILE                     a path CSV in the Path format
struct DemonstrationSource {
  std::string spec;     // as given
  std::string planner;  // empty for a file
  double seconds = 0;   // planner time limit; 0 = the default
  std::vector<std::pair<std::string, std::string>> planner_settings;  // KEY=VALUE in the order given
  std::string file;     // empty for a planner
  bool from_planner() const { return !planner.empty(); }
};

// Parses SPEC; InputError naming the flag and the reason. Setting names are
// checked by whoever makes the planner (make_demonstration, the suite file).
DemonstrationSource parse_demonstration_source(const std::string& spec);

// Default planning time of `planner:NAME` without SECONDS.
inline constexpr double kDefaultDemonstrationSeconds = 10.0;

// A demonstration as the learner sees it: the path's torques flown again in
// the training environment from the path's first state towards the scene's
// goal, so that its rewards and `done` flags are the scene's own and a
// demonstration is scored exactly like everything else.
struct Demonstration {
  DemonstrationSource source;
  EpisodeRecord episode;      // states and normalised actions, as an episode the agent flew
  double episode_return = 0;  // the paper's R of that flight
  bool landed = false;
  bool collided = false;
  int steps = 0;
};

// Replays `path` in `environment` (whose scene is the training scene). The
// actions are the torques normalised by `scaling` and clipped to [-1, 1],
// as the agent's own actions are stored. InputError for an empty path.
Demonstration replay_demonstration(const DemonstrationSource& source, const Path& path, UavEnvironment& environment,
                                   const ActionScaling& scaling);

}  // namespace uavbench::rl
