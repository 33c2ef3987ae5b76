#pragma once

#include <optional>
#include <string>
#include <vector>

#include "uavbench/env/path.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/rl/training/uav_task.hpp"
#include "uavbench/rl/training/observation_normalizer.hpp"

namespace uavbench::rl {

// Where a demonstration comes from, as `--demonstrations SPEC` names it:
//   planner:NAME[:SECONDS][:KEY=VALUE]...
//                            a planner run on the training scene before the
//                            first episode, with its settings changed by
//                            each KEY=VALUE (e.g. clearance_margin=0.2); the
//                            CLI or the suite runs it: rl never sees a
//                            planner, only its Path
//   library:DIR[:N]          every clean entry of a demonstration library
//                            (docs/demonstration-library.md), each an answer
//                            to its own query, or those of its first N
//                            indices (so that a library still growing hands
//                            in the same ones): the CLI or the suite reads it
//   dagger:TEACHER           an answer of TEACHER (a `uavbench demos --teacher`
//                            spec) from a state the learner visited, made
//                            during training (demo_dagger_every): the
//                            trainer names its own labels so
//   FILE                     a path CSV in the Path format
struct DemonstrationSource {
  std::string spec;     // as given
  std::string planner;  // empty for a file or a library
  double seconds = 0;   // planner time limit; 0 = the default
  std::vector<std::pair<std::string, std::string>> planner_settings;  // KEY=VALUE in the order given
  std::string file;     // a path file; empty otherwise
  std::string library;  // a library's directory; empty otherwise
  int library_entries = 0;  // N of library:DIR:N, the entries below that index; 0: all
  std::string teacher;  // a DAgger label's teacher; empty otherwise
  bool from_planner() const { return !planner.empty(); }
  bool from_library() const { return !library.empty(); }
  bool from_teacher() const { return !teacher.empty(); }
  // Each answers a query of its own: the path goes with its goal.
  bool has_own_goal() const { return from_library() || from_teacher(); }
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

// Replays `path` in `environment` (whose scene is the training scene)
// towards `goal`, or the scene's nominal goal without one (a planner plans
// to it; a library entry answers a query of its own). The actions are the
// torques normalised by `scaling` and clipped to [-1, 1], as the agent's own
// actions are stored. InputError for an empty path.
Demonstration replay_demonstration(const DemonstrationSource& source, const Path& path, UavEnvironment& environment,
                                   const ActionScaling& scaling, const std::optional<Goal>& goal = std::nullopt);

}  // namespace uavbench::rl
