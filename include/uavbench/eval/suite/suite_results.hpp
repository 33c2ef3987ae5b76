#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/range.hpp"
#include "uavbench/eval/suite/locomotion_result.hpp"

namespace uavbench {

// Everything the report needs of one finished cell, read from the files the
// cell's steps wrote (docs/cli.md, "A suite's cell files"). NaN marks what a
// cell does not have (a planner has no training curve, a learner no planning
// time).
struct CellResult {
  static constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

  std::string dir;     // relative to the suite directory
  std::string method;  // suite label
  std::string kind;    // "learner" or "planner"
  std::string name;    // agent or planner name
  std::string scene;      // as the suite names it
  std::string scene_ref;  // built-in name or absolute file, for load_scene()
  std::uint64_t seed = 0;
  int method_index = 0;  // order of the suite file
  int scene_index = 0;
  std::string status;  // "finished" or "no_path"
  std::string host;    // where it ran (cell.json's ran_on); "" in older cells

  // Replay and tracking of the final path (eval/summary.json).
  bool evaluated = false;
  bool success = false;
  bool collided = false;
  double total_return = kMissing;
  double min_clearance = kMissing;  // +inf without obstacles
  double track_rms_pos = kMissing;
  double track_max_pos = kMissing;
  double track_rms_yaw = kMissing;
  double track_max_yaw = kMissing;
  double saturated_fraction = kMissing;
  double tilt_limited_fraction = kMissing;  // controller capped the commanded tilt
  bool track_collided = false;
  bool track_reference_collided = false;  // the path itself runs through an obstacle
  bool track_lost = false;                // error grew past the tracker's limit; tracking stopped
  std::string vehicle;                    // "default" or the vehicle file the tracking used
  double path_max_yaw_rate = kMissing;    // largest |psi_dot| along the final path [rad/s]
  std::vector<double> path_yaw_rates;     // |psi_dot| of every state of the final path [rad/s]
  std::optional<Range> path_x, path_y;    // the final path's extent, which the top views take in [m]

  // Learners (train/curve.csv, train/evals.csv).
  int training_episodes = 0;
  int scene_start_episodes = 0;  // of them, flown from the scene's start (all but exploring starts)
  // Among the scene-start episodes; NaN without a curve.csv. A success ends
  // in the landing square, whether or not it hit an obstacle on the way.
  double training_successes = kMissing;
  double training_clean_successes = kMissing;  // successes without a collision
  double training_wall_s = kMissing;
  double training_steps = 0;  // environment steps, one gradient update each after the warm-up
  // The planning time of its planner demonstrations (train/run.json), part
  // of its compute time; 0 without.
  double demonstration_planning_s = 0.0;
  std::vector<DemonstrationRecord> demonstrations;  // what it learned from (train/run.json); none: empty
  int evaluations = 0;
  int last10_evaluations_landed = 0;
  // Of them, those without a collision; NaN when evals.csv does not record
  // collisions (runs from before it did).
  double last10_evaluations_clean = kMissing;
  int first_landing_episode = -1;  // first deterministic evaluation that landed

  // Planners (plan/run.json).
  double planning_time_s = kMissing;
  double time_to_first_solution_s = kMissing;  // first landing path; = planning time for planners that stop there
  double dubins_max_deviation_m = kMissing;    // Dubins planners: flown path's largest xy distance from the geometric one
  std::string plan_status;

  // Queries (queries/queries.json and queries.csv), when the suite gave
  // the scene a query file (docs/generalisation.md); per query, in id order.
  bool has_queries = false;
  std::string query_file;
  std::vector<double> query_returns;   // NaN: not answered
  std::vector<bool> query_clean;
  std::vector<double> query_answer_s;  // the answer's time: flight or planning
  std::vector<double> query_track_rms; // NaN: not tracked
  // Per query, whether it is easy (query_difficulty.hpp); empty when the
  // scene does not load from its name or leaves z free: no split then.
  std::vector<bool> query_easy;
  double queries_answer_s_total = kMissing;
  double query_time_limit_s = kMissing;  // planners: each query's time limit (queries.json)
  // A learner with a fallback (queries-fallback/, docs/generalisation.md):
  // the same queries answered by its policy, and by the planner where the
  // flight did not land clean; per query as above, each answer's time the
  // flight, its replay and the planning.
  struct FallbackQueries {
    std::string teacher;
    std::vector<double> returns;  // NaN: not answered
    std::vector<bool> clean;
    std::vector<double> answer_s;
    std::vector<double> track_rms;
    double planner_s_total = kMissing;  // every asked query's planning time
  };
  std::optional<FallbackQueries> fallback;
  // The fallback's planning time counted in the compute time: 0 but in the
  // report's LABEL+fallback row (a learner's compute is its training and
  // every teacher second).
  double fallback_planning_s = 0.0;
  // The scene's further query files (queries-2/, queries-3/, ...; docs/
  // suites.md, "Queries"), in order: each the cell as if that file were its
  // only one, every query field above read from its folders. Empty without.
  std::vector<CellResult> further_query_files;

  // A learner on a MuJoCo task (docs/mujoco.md): no path, no eval step, no
  // curve.csv of the UAV loop's columns; none of the fields above but who
  // and where it is applies.
  std::optional<LocomotionCellResult> locomotion;

  double compute_time_s() const {
    return kind == "learner" ? training_wall_s + demonstration_planning_s + fallback_planning_s : planning_time_s;
  }
};

// Reads every cell of the suite in `dir` that has a cell.json.
std::vector<CellResult> read_suite_results(const std::string& dir);

// A cell that failed and has not finished since (failed.json, no cell.json).
struct FailedCell {
  std::string dir;  // cells/METHOD/SCENE/seed-K
  std::string method, scene;
  std::string reason;  // the failing step and the last line of its log
};
std::vector<FailedCell> read_failed_cells(const std::string& dir);

}  // namespace uavbench
