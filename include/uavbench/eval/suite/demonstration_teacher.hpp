#pragma once

// The teacher of a demonstration library (`uavbench demos --teacher`,
// docs/demonstration-library.md): one registered planner, or a chain
// "A+B" in which B starts from A's path (B must take a `warm_start` path
// file, as the NLopt planners do) and the better clean answer of the two
// is kept. Each part is a planner spec as `--demonstrations planner:`
// reads it, without the prefix: NAME[:SECONDS][:KEY=VALUE]..., e.g.
//   ompl-sst:5
//   ompl-sst:5+nlopt-slsqp:10
//   dubins-bitstar:2:goal_bias=0.1+nlopt-slsqp:5:starts=2
// This room sees planners; the library's form (eval/queries) does not.

#include <cstdint>
#include <filesystem>
#include <string>

#include "uavbench/env/path.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/eval/queries/demonstration_library.hpp"
#include "uavbench/rl/training/demonstration.hpp"

namespace uavbench::eval {

// An answer to one query: the entry (query fields included) and the kept
// replayed path (empty when no answer is clean).
struct TeacherAnswer {
  LibraryEntry entry;
  Path path;
};

class DemonstrationTeacher {
 public:
  // Parses and checks `spec` (planner names, SECONDS, settings) by making
  // each planner once; InputError with one line naming --teacher otherwise.
  explicit DemonstrationTeacher(const std::string& spec);

  const std::string& spec() const { return spec_; }
  bool chained() const { return !second_.planner.empty(); }
  // Whether the first planner takes a warm start (a path file), as the
  // NLopt planners do, and the spec leaves it to the caller.
  bool takes_warm_start() const { return first_takes_warm_start_; }

  // Plans `query` in scene_for_query(scene, query): the first planner with
  // seed planner_seed(query_seed, 1), then (chained) the second from the
  // first's replayed path with planner_seed(query_seed, 2); replays every
  // answer and keeps the clean one of highest return (the first on a tie).
  // `scratch` is a directory for the warm-start files. A planner that
  // throws is recorded as status "error" with its message. `warm_start`
  // (may be null; `eval --fallback` gives the policy's own flight) is the
  // first planner's warm start when it takes_warm_start(), else unused.
  TeacherAnswer answer(const Scene& scene, const Query& query, std::uint64_t query_seed,
                       const std::filesystem::path& scratch, const Path* warm_start = nullptr) const;

 private:
  std::string spec_;
  rl::DemonstrationSource first_;
  rl::DemonstrationSource second_;  // planner "" for one planner
  bool first_takes_warm_start_ = false;
};

// The seed of stage `stage` (1, 2) of a query: its own stream, apart from
// the query's draw.
std::uint64_t teacher_stage_seed(std::uint64_t query_seed, int stage);

}  // namespace uavbench::eval
