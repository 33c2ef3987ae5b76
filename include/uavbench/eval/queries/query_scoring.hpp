#pragma once

// Scoring many queries the same way for every method (docs/generalisation.md):
// each answer's path is replayed in the scene fixed at its query (never
// scored by its producer) and flown by the hexarotor, and the time the
// answer took is kept beside it.

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/env/collision_world.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene.hpp"
#include "uavbench/eval/tracking/path_tracker.hpp"
#include "uavbench/eval/tracking/vehicle_file.hpp"

namespace uavbench::eval {

// QueryOutcome::source of an answer the policy's own flight gave.
inline constexpr const char* kPolicySource = "policy";

// How a method answered one query.
struct QueryAnswer {
  QueryAnswer() = default;
  QueryAnswer(Path path_, double answer_s_, std::string status_)
      : path(std::move(path_)), answer_s(answer_s_), status(std::move(status_)) {}

  Path path;             // empty: no answer (a planner that found nothing)
  double answer_s = 0.0; // policy: the flight's wall time; planner: its planning time
  std::string status;    // "flown" for a policy; the planner's status
  // eval --fallback (QueryOutcome's fields of the same names); empty source: none.
  std::string source;
  double policy_s = kNotMeasured;
  double fallback_s = kNotMeasured;
};

// One row of queries.csv: the query itself, so that the file stands alone,
// then how it was answered.
struct QueryOutcome {
  int query = 0;
  UavState start;
  Goal goal;
  std::string status;
  bool answered = false;
  bool landed = false;
  bool clean = false;  // landed without a collision
  bool collided = false;
  double total_return = kNotMeasured;
  int steps = 0;
  double min_clearance = kNotMeasured;  // +infinity without obstacles
  double answer_s = kNotMeasured;
  double track_rms_pos = kNotMeasured;
  double track_max_pos = kNotMeasured;
  bool track_lost = false;
  // With eval --fallback only (three more columns of queries.csv): who
  // answered, "policy" or the teacher's planner whose path was kept; the
  // policy's flight and its replay [s]; the planners' planning time when
  // they were asked (NaN otherwise). answer_s is the whole: the flight,
  // the replay and the fallback's wall time.
  std::string source;
  double policy_s = kNotMeasured;
  double fallback_s = kNotMeasured;
};

class QueryScorer {
 public:
  QueryScorer(const Scene& scene, const VehicleConfig& vehicle);

  // Replays the answer in scene_for_query(scene, query) and tracks the
  // replayed path; `flown` (may be null) receives the replayed path.
  QueryOutcome score(const Query& query, const QueryAnswer& answer, Path* flown = nullptr) const;

 private:
  Scene scene_;
  CollisionWorld world_;  // obstacles only: the same for every query
  PathTracker tracker_;
};

// Every query answered by `answer` and scored, in order: the rows of
// queries.csv and the flown paths of the answered ones. Says on stderr,
// as `who`, how many are done every `progress_every` queries.
struct QueryRun {
  std::vector<QueryOutcome> outcomes;
  std::vector<std::pair<int, Path>> paths;
};
QueryRun answer_queries(const QueryScorer& scorer, const std::vector<Query>& queries,
                        const std::function<QueryAnswer(const Query&)>& answer, const std::string& who, int progress_every);

// The aggregates of the outcomes; identity fields (scene, files, method,
// the fallback's teacher) are left to the caller. Given `easy` (one flag
// per outcome, query_difficulty.hpp), the clean landings of the easy and
// the hard ones too; outcomes with a source give the fallback's block.
QueriesSummary summarise_queries(const std::vector<QueryOutcome>& outcomes, const std::vector<bool>* easy = nullptr);

// The q-quantile (0..1) of `values` by linear interpolation; NaN when empty.
double quantile(std::vector<double> values, double q);

std::string query_outcomes_csv(const std::vector<QueryOutcome>& outcomes);
std::vector<QueryOutcome> read_query_outcomes_csv(const std::string& file);

// Every answered query's flown path, one block of rows per query, with a
// leading column `query` (the columns of path.csv after it).
std::string query_paths_csv(const std::vector<std::pair<int, Path>>& paths);

// Writes queries.csv, paths.csv and queries.json into `out`, all or none.
void write_query_results(const std::filesystem::path& out, const QueriesSummary& summary,
                         const std::vector<QueryOutcome>& outcomes, const std::vector<std::pair<int, Path>>& paths);

}  // namespace uavbench::eval
