#pragma once

// Queries: (start, goal) pairs of a randomised scene, held out from training
// so that every method is scored on the same ones (docs/generalisation.md).
// A planner answers each query by planning in the scene fixed at that start
// and goal; a policy answers it with one flight.

#include <cstdint>
#include <string>
#include <vector>

#include "uavbench/env/scene.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

struct Query {
  int id = 0;  // 0, 1, ... in the file's order
  UavState start;
  Goal goal;
  bool operator==(const Query&) const = default;
};

// `count` queries drawn from the scene's start and goal ranges, the same for
// the same seed on every machine. Query i comes from its own seed (derived
// from `seed` and i), so the first n of a longer set are the set of n.
// InputError when count < 1 or the scene has nothing to draw (fixed start
// and goal).
std::vector<Query> draw_queries(const Scene& scene, int count, std::uint64_t seed);

// CSV with header query,x,y,z,psi,psi_dot,goal_x,goal_y (max_digits10).
std::string queries_csv(const std::vector<Query>& queries);

// Reads a query file: the header's columns, ids 0, 1, ... in order, finite
// numbers; InputError naming the file, the line and the reason.
std::vector<Query> read_queries_csv(const std::string& file);
// The same from text, named by `origin`.
std::vector<Query> parse_queries_csv(const std::string& text, const std::string& origin);

// Every query's start inside the scene's start ranges and goal inside its
// goal ranges (to rounding): queries of another scene are refused, naming
// the first one outside and the scene.
void check_queries_for_scene(const std::vector<Query>& queries, const Scene& scene, const std::string& origin);

// The scene with its start and goal fixed at the query's: what a planner
// plans in, and what replay() scores a query's path in.
Scene scene_for_query(const Scene& scene, const Query& query);

bool is_randomised(const Scene& scene);

}  // namespace uavbench
