#pragma once

// The files a suite cell holds, declared once for every writer and every
// reader (docs/suites.md, "Cell files"): where each lives in the cell (a
// CellFile below), and its record (one struct each with its JSON mapping)
// or its CSV columns (one struct of column names each):
//
//   config.json            CellConfig          what the cell is made with (suite runner)
//   cell.json              CellRecord          the finished cell (suite runner); failed.json too
//   train/run.json         TrainRunRecord      a training run (rl trainer)
//   train/curve.csv        CurveColumns        one row per training episode (LocomotionCurveColumns on MuJoCo)
//   train/evals.csv        EvalsColumns        one row per evaluation (LocomotionEvalsColumns on MuJoCo)
//   train/path.csv         PathColumns         the final deterministic rollout
//   plan/run.json          PlanRunRecord       a planning run (`uavbench plan`)
//   plan/path.csv          PathColumns         the planner's path
//   eval/summary.json      EvalSummary         replay and tracking (`uavbench eval`)
//   eval/tracking.csv      TrackingColumns     the tracked flight, kept for figure seeds only
//   queries/queries.json   QueriesSummary      many queries answered (`eval`/`plan --queries`)
//   queries/queries.csv    (eval/queries)      one row per query; its reader and writer are query_scoring's
//   queries/paths.csv      (eval/queries)      the answered queries' paths
//   queries-fallback/      (the three above)   a learner with a fallback: the same queries, a planner
//                                              answering where the policy's flight does not land clean
//   queries-K/, queries-K-fallback/            the scene's query file K = 2, 3, ... (queries_step_files)
//
// They live in core because rl writes run.json and may use only core and env.
//
// Writing: nlohmann's objects keep their keys sorted, so the files come out
// in alphabetical key order whatever the order of the fields here; a number
// keeps the C++ type of its field (an int prints as 2000, a double as
// 2000.0), and a non-finite double is written as null (JSON has no
// infinity).
//
// Reading: cells of older sessions lack fields that came later, so a missing
// field takes its default (NaN for a measured number: "not measured"), and
// only what a reader cannot do without throws. A key renamed to the
// outputs' one vocabulary (`landed`, `clean`) still reads under its old name
// (`success`), so that committed cells load and their reports stay as they are.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_columns.hpp"  // the CSV files' columns

namespace uavbench {

inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// --- Where each file lives -------------------------------------------------

// A cell is cells/METHOD/SCENE/seed-K/ of a suite. Each step of it runs a
// command with --out set to the step's folder, so a file is named twice:
// by the command, inside its --out (`name`), and by the suite, inside the
// cell (`step`/`name`). The cell's own files have no step.
struct CellFile {
  const char* step;  // "train", "plan", "eval", "queries"; "" for the cell's own files
  const char* name;  // as the step's command writes it into --out

  std::filesystem::path in_cell(const std::filesystem::path& cell_dir) const {
    return *step ? cell_dir / step / name : cell_dir / name;
  }
  std::filesystem::path in_out(const std::filesystem::path& out_dir) const { return out_dir / name; }
  std::string in_cell_text() const { return in_cell({}).generic_string(); }  // "train/curve.csv"
};

// The steps' folders, which are also the names of their logs (train.log).
inline constexpr const char* kTrainStep = "train";
inline constexpr const char* kPlanStep = "plan";
inline constexpr const char* kEvalStep = "eval";
inline constexpr const char* kQueriesStep = "queries";
inline constexpr const char* kQueriesFallbackStep = "queries-fallback";  // `eval --queries --fallback`

inline constexpr CellFile kCellConfigFile{"", "config.json"};
inline constexpr CellFile kCellRecordFile{"", "cell.json"};
inline constexpr CellFile kCellFailedFile{"", "failed.json"};
inline constexpr CellFile kTrainRunFile{kTrainStep, "run.json"};
inline constexpr CellFile kTrainCurveFile{kTrainStep, "curve.csv"};
inline constexpr CellFile kTrainEvalsFile{kTrainStep, "evals.csv"};
inline constexpr CellFile kTrainPathFile{kTrainStep, "path.csv"};
inline constexpr CellFile kTrainLossesFile{kTrainStep, "losses.csv"};
inline constexpr CellFile kTrainPolicyFile{kTrainStep, "policy.bin"};  // the final checkpoint
inline constexpr CellFile kTrainBestFile{kTrainStep, "best.bin"};      // the best evaluated checkpoint
inline constexpr CellFile kTrainStateFile{kTrainStep, "training_state.bin"};  // --resume; not kept in results/
inline constexpr CellFile kPlanRunFile{kPlanStep, "run.json"};
inline constexpr CellFile kPlanPathFile{kPlanStep, "path.csv"};
inline constexpr CellFile kEvalSummaryFile{kEvalStep, "summary.json"};
inline constexpr CellFile kEvalTrackingFile{kEvalStep, "tracking.csv"};
inline constexpr CellFile kEvalEpisodesFile{kEvalStep, "episodes.csv"};  // a MuJoCo policy's evaluation
inline constexpr CellFile kQueriesSummaryFile{kQueriesStep, "queries.json"};
inline constexpr CellFile kQueriesOutcomesFile{kQueriesStep, "queries.csv"};
inline constexpr CellFile kQueriesPathsFile{kQueriesStep, "paths.csv"};
inline constexpr CellFile kFallbackSummaryFile{kQueriesFallbackStep, "queries.json"};
inline constexpr CellFile kFallbackOutcomesFile{kQueriesFallbackStep, "queries.csv"};

// The step of a scene's query file `file_number` (docs/suites.md,
// "Queries"): file 1 is queries/ (queries-fallback/), each further file K
// its own queries-K/ (queries-K-fallback/) with the same three files, so
// that adding a file to a suite adds steps and leaves the first one's.
struct QueriesStepFiles {
  std::string step;  // also its log's name
  std::filesystem::path summary(const std::filesystem::path& cell_dir) const { return cell_dir / step / kQueriesSummaryFile.name; }
  std::filesystem::path outcomes(const std::filesystem::path& cell_dir) const { return cell_dir / step / kQueriesOutcomesFile.name; }
  std::filesystem::path paths(const std::filesystem::path& cell_dir) const { return cell_dir / step / kQueriesPathsFile.name; }
};
inline QueriesStepFiles queries_step_files(std::size_t file_number, bool fallback) {
  std::string step = kQueriesStep;
  if (file_number > 1) step += "-" + std::to_string(file_number);
  return {fallback ? step + "-fallback" : step};
}

// The final path of a learner's or a planner's cell.
inline const CellFile& final_path_file(bool learner) { return learner ? kTrainPathFile : kPlanPathFile; }

// eval/tracking.csv is ~340 kB a cell, so the suites committed in results/
// keep it only where a report draws it: the tracking figure of a scene
// draws each method's lowest seed, when that seed is at most
// kLastTrackingFigureSeed, and .gitignore keeps the tracking.csv of seed-0
// and seed-1 only (summary.json has every cell's tracking numbers). A
// method whose lowest seed is higher is left out of the figure, which says so.
inline constexpr std::uint64_t kLastTrackingFigureSeed = 1;

// --- Reading and writing ---------------------------------------------------

// The file as written: JSON indented by 2 and a final newline.
std::string cell_file_text(const nlohmann::json& record);

// A cell file's JSON; InputError naming the file when it is not JSON.
nlohmann::json read_cell_json(const std::filesystem::path& file);

// A record from its file; InputError naming the file when it is not JSON or
// a field has the wrong type (or one it cannot do without is missing).
template <typename Record>
Record read_cell_record(const std::filesystem::path& file);

// --- config.json -----------------------------------------------------------

// What a cell's result depends on besides scene and seed: a cell made with
// other settings is not the suite's cell.
struct CellConfig {
  std::string name;                   // agent or planner
  std::vector<std::string> settings;  // "key=value", as the suite file gives them
  std::optional<int> episodes;        // learners on UAV scenes
  std::optional<double> time_limit_s; // planners
  std::vector<std::string> demonstrations;  // learners' --demonstrations; absent from the file when none
  // Digest of the contents the cell read (scene, vehicle and demonstration
  // files), so that a resume notices an edited file; absent in older cells.
  std::optional<std::string> inputs_digest;
  // Learners on MuJoCo tasks (docs/mujoco.md): environment steps, in place
  // of episodes; absent from the file of every other cell.
  std::optional<std::uint64_t> steps;
  // Learners: the planner that answers a query where the policy's flight
  // does not land clean (`eval --fallback`); absent from the file when
  // none, so that the cells made before it keep their config.
  std::string fallback;

  friend bool operator==(const CellConfig&, const CellConfig&) = default;
};
void to_json(nlohmann::json& j, const CellConfig& config);
void from_json(const nlohmann::json& j, CellConfig& config);

// --- cell.json (and failed.json) ------------------------------------------

// One step of a cell as it ran.
struct CellStepRecord {
  std::string step;               // "train", "plan", "eval"
  std::vector<std::string> argv;  // the command line, program first
  int exit_code = 0;
  double wall_s = 0.0;
  // A further query file's step (queries-K): the digest of that file, so
  // that a resume notices it edited; absent from every other step.
  std::optional<std::string> inputs_digest;
};
void to_json(nlohmann::json& j, const CellStepRecord& step);
void from_json(const nlohmann::json& j, CellStepRecord& step);

// Where a cell ran (docs/suites.md, "On a cluster"): the local process pool
// or a Slurm array task, and the host.
struct CellPlace {
  std::string backend;  // "local" or "slurm"
  std::string host;
  std::optional<std::string> slurm_job_id;   // the array's job id
  std::optional<int> slurm_task_id;          // SLURM_ARRAY_TASK_ID
  bool operator==(const CellPlace&) const = default;
};
void to_json(nlohmann::json& j, const CellPlace& place);
void from_json(const nlohmann::json& j, CellPlace& place);

struct CellRecord {
  std::string method;  // the suite's label
  std::string kind;    // "learner" or "planner"
  std::string name;    // agent or planner
  std::string scene;   // as the suite names it
  std::string scene_ref;  // what load_scene() takes; old cells: the scene
  std::uint64_t seed = 0;
  int method_index = 0;  // order of the suite file
  int scene_index = 0;
  std::string status;  // "finished", "no_path", "failed"
  bool resumed_training = false;
  std::optional<CellConfig> config;  // absent in cells older than config.json
  std::vector<CellStepRecord> steps;  // not written while empty
  std::optional<std::string> reason;  // failed.json: the failing step and its log's last line
  std::optional<CellPlace> ran_on;    // absent in cells older than the Slurm backend
};
void to_json(nlohmann::json& j, const CellRecord& cell);
void from_json(const nlohmann::json& j, CellRecord& cell);

// --- train/run.json ---------------------------------------------------------

// One demonstration a run learned from (docs/learners.md, "Demonstrations"):
// where it came from and how it scored when replayed in the training scene.
struct DemonstrationRecord {
  std::string source;   // the --demonstrations SPEC as given
  std::string planner;  // empty for a path file
  std::map<std::string, std::string> planner_settings;
  std::string planner_status;              // to_string(PlanStatus); empty for a file
  double planning_time_s = kNotMeasured;   // the planner's time; NaN (null) for a file
  double time_limit_s = kNotMeasured;
  std::uint64_t planner_seed = 0;
  // From a library (`library:DIR`), one record for all its entries: their
  // count and how many landed clean in the training environment; the
  // planner is its teacher, the planning time every entry's summed, and
  // the replay's numbers are the mean return, the total steps, whether all
  // landed and whether any collided. 0 for a single demonstration.
  int entries = 0;
  int entries_clean = 0;
  // The replay in the training environment.
  double episode_return = kNotMeasured;
  bool landed = false;
  bool collided = false;
  int steps = 0;
  // The replay in the scene's own environment, where every score is taken;
  // only when the training scene is not it (landing_margin, obstacle_margin,
  // landing_bonus, landing_centring).
  struct SceneReplay {
    double episode_return = kNotMeasured;
    bool landed = false;
    bool collided = false;
    bool landed_clean() const { return landed && !collided; }
  };
  std::optional<SceneReplay> on_scene;
  // The replay every score compares with: on the scene's own, which is the
  // training scene's when there is no second one.
  SceneReplay scene_replay() const { return on_scene ? *on_scene : SceneReplay{episode_return, landed, collided}; }
};
void to_json(nlohmann::json& j, const DemonstrationRecord& demonstration);
void from_json(const nlohmann::json& j, DemonstrationRecord& demonstration);

struct TrainRunRecord {
  struct Versions {
    std::string uavbench, eigen, math_backend, compiler;
    std::uint32_t checkpoint_format = 0;
  };
  struct Timings {
    double wall_s = 0.0;  // all sessions of a resumed run
    double update_s = 0.0;
    std::uint64_t updates = 0;
    std::uint64_t env_steps = 0;
    double update_ms_mean = 0.0;
  };
  struct Results {
    int training_successes = 0;
    std::uint64_t evaluations = 0;
    int evals_landed_last10 = 0;
    std::optional<double> best_eval_return;  // null before the first evaluation
    int best_eval_episode = -1;
    // The final deterministic rollout (path.csv), once the run is complete.
    std::optional<double> final_return;
    std::optional<bool> final_success;
    std::optional<int> final_steps;
    std::optional<bool> final_collided;
  };

  std::string command_line;
  std::string status;  // running, complete, interrupted, diverged
  std::string agent;
  std::string scene;  // as given (built-in name or file)
  std::uint64_t seed = 0;
  int episodes = 0;       // the target
  int episodes_done = 0;
  int threads = 1;
  std::map<std::string, std::string> config;  // trainer and agent settings
  Versions versions;
  Timings timings;
  Results results;
  std::optional<std::string> divergence;  // the losses that stopped a diverged run
  // "demonstrations": absent from the file when empty.
  std::vector<DemonstrationRecord> demonstrations;
  // A MuJoCo run (docs/mujoco.md): counted in environment steps; "locomotion"
  // is absent from a UAV run's file. episodes/episodes_done then count the
  // episodes it happened to take (episodes = episodes_done).
  struct Locomotion {
    std::uint64_t target_steps = 0;
    std::uint64_t steps_done = 0;
    int eval_episodes = 0;
    std::optional<double> final_eval_return;  // mean over the last evaluation's episodes
    std::optional<double> final_eval_std;
    std::optional<double> best_eval_return;
    std::uint64_t best_eval_steps = 0;
    std::optional<double> final_velocity_error;  // velocity goals only
    double env_s = 0.0;                          // time in MuJoCo's steps (training)
    bool her_relabels = false;                   // false on a task without a goal, whatever the agent
  };
  std::optional<Locomotion> locomotion;
};
// Reading needs episodes, episodes_done and timings.wall_s (what the suite's
// progress is told from); the rest defaults.
void to_json(nlohmann::json& j, const TrainRunRecord& run);
void from_json(const nlohmann::json& j, TrainRunRecord& run);

// --- plan/run.json ----------------------------------------------------------

// A path re-scored by replaying its torques (never the producer's numbers).
// "landed" (older files: "success") and "clean" (landed without a collision,
// written for the reader; read from landed and collided).
struct ReplayScore {
  double total_return = 0.0;
  bool landed = false;
  bool collided = false;
  int collision_steps = 0;
  int steps = 0;
  double min_clearance = kNotMeasured;         // +infinity (null) without obstacles
  double max_state_difference = kNotMeasured;  // +infinity (null) when the lengths differ
};
void to_json(nlohmann::json& j, const ReplayScore& score);
void from_json(const nlohmann::json& j, ReplayScore& score);

struct PlanRunRecord {
  std::string planner;
  std::string scene;         // the scene's name
  std::string scene_source;  // as given (built-in name or file)
  std::uint64_t seed = 0;
  double time_limit_s = 0.0;
  std::map<std::string, std::string> settings;
  std::string status;  // to_string(PlanStatus)
  std::string message;
  double planning_time_s = kNotMeasured;
  std::optional<double> time_to_first_solution_s;  // null: no solution found
  std::map<std::string, double> statistics;        // non-finite: null
  std::string uavbench_version;
  std::optional<ReplayScore> replay;  // absent without a path
};
void to_json(nlohmann::json& j, const PlanRunRecord& run);
void from_json(const nlohmann::json& j, PlanRunRecord& run);

// --- eval/summary.json ------------------------------------------------------

// One sampled start/goal of a randomised scene (eval --policy).
struct EvalEpisode {
  std::optional<std::uint64_t> seed;  // null on a fixed scene
  double total_return = 0.0;
  bool landed = false;  // older files: "success"
  bool collided = false;
  int steps = 0;
  bool clean() const { return landed && !collided; }
};
void to_json(nlohmann::json& j, const EvalEpisode& episode);
void from_json(const nlohmann::json& j, EvalEpisode& episode);

// A MuJoCo policy's deterministic evaluation (docs/mujoco.md): episodes
// from the evaluation starts of its run's seed. It has no path, so none of
// EvalSummary's replay and tracking fields; the file holds scene, source
// and this block ("locomotion"). Older files have these keys at the top
// level (with "episodes" the count), and read the same.
struct LocomotionEvalSummary {
  std::string agent;
  std::uint64_t seed = 0;  // the run's: its evaluation starts
  int episodes = 0;
  int max_episode_steps = 0;
  double mean_return = kNotMeasured;
  double std_return = kNotMeasured;
  double min_return = kNotMeasured;
  double max_return = kNotMeasured;
  double mean_steps = kNotMeasured;
  int terminated_episodes = 0;  // ended by the task (fallen) before the time limit
  std::optional<double> velocity_error;  // velocity-goal tasks only
};

// Clearances are +infinity without obstacles (null in the file); a number
// an older summary lacks reads as NaN. "landed" reads "success" in older
// files; "clean" (landed without a collision) is written for readers and
// computed from the two on reading.
struct EvalSummary {
  std::string scene;
  std::string source;  // the path file or the policy's checkpoint
  // 1. Replay.
  double total_return = kNotMeasured;
  int steps = 0;
  bool landed = false;
  bool collided = false;
  int collision_steps = 0;
  double min_clearance = kNotMeasured;
  double replay_mismatch = kNotMeasured;  // producer's states vs what its torques fly
  // 2. Tracking by the hexarotor.
  double track_rms_pos = kNotMeasured;
  double track_max_pos = kNotMeasured;
  double track_rms_yaw = kNotMeasured;
  double track_max_yaw = kNotMeasured;
  double track_saturated_fraction = kNotMeasured;
  double track_tilt_limited_fraction = kNotMeasured;
  double track_max_tilt_deg = kNotMeasured;
  bool track_collided = false;
  int track_collision_ticks = 0;
  double track_min_clearance = kNotMeasured;
  bool track_reference_collided = false;
  double track_reference_min_clearance = kNotMeasured;
  bool track_lost = false;
  double track_duration_s = kNotMeasured;
  std::string track_mode;
  double track_wall_s = kNotMeasured;
  std::string vehicle;  // "default" or the vehicle file
  // A randomised scene's sampled starts and goals, scored beside the
  // tracked nominal flight (written only then).
  std::vector<EvalEpisode> episodes;
  double landed_rate = kNotMeasured;  // older files: "success_rate"
  double clean_rate = kNotMeasured;
  double mean_return = kNotMeasured;
  // A MuJoCo policy's evaluation: set, and then the only thing written
  // beside scene and source.
  std::optional<LocomotionEvalSummary> locomotion;

  bool clean() const { return landed && !collided; }
};
void to_json(nlohmann::json& j, const EvalSummary& summary);
void from_json(const nlohmann::json& j, EvalSummary& summary);

// --- queries/queries.json --------------------------------------------------

// Clean landings among some of the queries (docs/generalisation.md,
// "Statistics"); written with the rate and its 95% Wilson interval.
struct CleanCount {
  int queries = 0;
  int clean = 0;
};

// `eval --fallback TEACHER`: the planner answered where the policy's flight
// did not land clean (docs/generalisation.md, "Fallback to a planner").
struct QueriesFallback {
  std::string teacher;    // the planner spec, as given
  int policy_clean = 0;   // clean landings of the policy's own flights
  int asked = 0;          // flights that did not land clean: the planner was asked
  int planner_clean = 0;  // of those, answered clean by the planner
  double planner_s_total = kNotMeasured;   // the planners' planning time, every asked query
  double planner_s_median = kNotMeasured;  // over the asked queries
};

// A method scored over a query file (docs/generalisation.md): the
// aggregates of queries.csv, one row per query beside it.
struct QueriesSummary {
  std::string scene;       // the randomised scene the queries belong to
  std::string query_file;  // as given
  std::string method;      // "policy" or "planner"
  std::string source;      // the policy's checkpoint or the planner's name
  double time_limit_s = kNotMeasured;  // planners: per query
  int queries = 0;
  int answered = 0;  // a path came back (planners may find none)
  int landed = 0;
  int clean = 0;     // landed without a collision
  double clean_rate = kNotMeasured;
  double mean_return = kNotMeasured;  // over the answered queries
  // Time per answer: a policy's whole flight (forward passes and steps), a
  // planner's planning time.
  double answer_s_median = kNotMeasured;
  double answer_s_p95 = kNotMeasured;
  double answer_s_total = kNotMeasured;
  double track_rms_pos_mean = kNotMeasured;  // over the tracked (answered) queries
  int track_lost = 0;
  std::string vehicle;  // "default" or the vehicle file
  // Easy queries (a straight segment or the shortest Dubins curve lands
  // clean) and the rest; absent from files written before the split.
  std::optional<CleanCount> easy, hard;
  std::optional<QueriesFallback> fallback;  // eval --fallback only
};
void to_json(nlohmann::json& j, const QueriesSummary& summary);
void from_json(const nlohmann::json& j, QueriesSummary& summary);

}  // namespace uavbench
