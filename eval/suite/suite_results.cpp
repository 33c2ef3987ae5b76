#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <tuple>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"
#include "uavbench/eval/suite/query_difficulty.hpp"
#include "uavbench/eval/suite/suite_file.hpp"
#include "uavbench/eval/suite/suite_results.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"

namespace uavbench {

namespace fs = std::filesystem;

namespace {

void read_training(const fs::path& cell_dir, CellResult* r) {
  using C = CurveColumns;
  using E = EvalsColumns;
  if (const fs::path file = kTrainCurveFile.in_cell(cell_dir); fs::exists(file)) {
    const CsvTable curve = CsvTable::read(file.string());
    r->training_episodes = static_cast<int>(curve.rows());
    // Episodes from a random start (exploring_starts) are not the scene's
    // task: successes count those flown from the scene's start.
    const std::vector<double> success = curve.numbers(C::kSuccess);
    const std::vector<double> random_start =
        curve.has_column(C::kRandomStart) ? curve.numbers(C::kRandomStart) : std::vector<double>(success.size(), 0.0);
    const std::vector<double> collided = curve.numbers(C::kCollided);
    r->training_successes = 0;
    r->training_clean_successes = 0;
    for (std::size_t i = 0; i < success.size(); ++i) {
      if (random_start[i] != 0.0) continue;
      ++r->scene_start_episodes;
      r->training_successes += success[i] != 0.0;
      r->training_clean_successes += success[i] != 0.0 && collided[i] == 0.0;
    }
    for (double n : curve.numbers(C::kSteps)) r->training_steps += n;
    if (curve.rows() > 0) r->training_wall_s = curve.number(curve.rows() - 1, C::kWallS);
  }
  // A learner taught by planners also spent their time (docs/learners.md, "Demonstrations").
  if (const fs::path file = kTrainRunFile.in_cell(cell_dir); fs::exists(file)) {
    const nlohmann::json run = read_cell_json(file);
    if (run.contains("demonstrations")) {
      r->demonstrations = run.at("demonstrations").get<std::vector<DemonstrationRecord>>();
      for (const DemonstrationRecord& d : r->demonstrations) {
        if (std::isfinite(d.planning_time_s)) r->demonstration_planning_s += d.planning_time_s;
      }
    }
  }
  if (const fs::path file = kTrainEvalsFile.in_cell(cell_dir); fs::exists(file)) {
    const CsvTable evals = CsvTable::read(file.string());
    const std::vector<double> success = evals.numbers(E::kSuccess);
    const std::vector<double> episode = evals.numbers(E::kEpisode);
    r->evaluations = static_cast<int>(success.size());
    bool collisions_recorded = evals.has_column(E::kCollided);
    double clean = 0;
    for (std::size_t i = 0; i < success.size(); ++i) {
      if (success[i] != 0.0 && r->first_landing_episode < 0) r->first_landing_episode = static_cast<int>(episode[i]);
      if (i + 10 < success.size()) continue;
      r->last10_evaluations_landed += success[i] != 0.0;
      if (!collisions_recorded) continue;
      const std::optional<double> collided = evals.number_or_blank(i, E::kCollided);
      if (!collided) collisions_recorded = false;  // a row resumed from before the column
      else clean += success[i] != 0.0 && *collided == 0.0;
    }
    if (collisions_recorded && !success.empty()) r->last10_evaluations_clean = clean;
  }
}

// The file `file` (cell.json, failed.json) of each cell
// (cells/METHOD/SCENE/seed-K/), sorted. A suite running beside the report
// removes the directories of cells it restarts, so a directory that
// vanishes during the walk is skipped, not an error.
std::vector<fs::path> cell_files(const fs::path& cells, const CellFile& file = kCellRecordFile) {
  auto subdirectories = [](const fs::path& dir) {
    std::vector<fs::path> dirs;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->is_directory(ec)) dirs.push_back(it->path());
    }
    return dirs;
  };
  std::vector<fs::path> files;
  for (const fs::path& method : subdirectories(cells)) {
    for (const fs::path& scene : subdirectories(method)) {
      for (const fs::path& seed : subdirectories(scene)) {
        std::error_code ec;
        if (fs::is_regular_file(file.in_cell(seed), ec)) files.push_back(file.in_cell(seed));
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// `reading` names the file whose fields are being read, for the error
// message when one has the wrong type.
// The easy/hard split of a cell's queries; none when its scene is not one
// that loads by name (a scene file given relative to another folder).
std::vector<bool> easy_split(const std::string& scene_name, const std::vector<eval::QueryOutcome>& outcomes) {
  try {
    return eval::easy_outcomes(load_scene(scene_name), outcomes);
  } catch (const InputError&) {
    return {};
  }
}

// The answers to the scene's query file `file_number` (its queries-K/ and
// queries-K-fallback/), in place of any read before.
void read_query_answers(const fs::path& cell_dir, std::size_t file_number, CellResult* result, fs::path* reading) {
  CellResult& r = *result;
  r.has_queries = false;
  r.query_file.clear();
  r.query_returns.clear();
  r.query_clean.clear();
  r.query_answer_s.clear();
  r.query_track_rms.clear();
  r.query_easy.clear();
  r.queries_answer_s_total = r.query_time_limit_s = CellResult::kMissing;
  r.fallback.reset();
  const QueriesStepFiles own = queries_step_files(file_number, false);
  const QueriesStepFiles with_fallback = queries_step_files(file_number, true);
  if (fs::exists(own.summary(cell_dir))) {
    *reading = own.summary(cell_dir);
    const QueriesSummary summary = read_cell_json(*reading).get<QueriesSummary>();
    *reading = own.outcomes(cell_dir);
    r.has_queries = true;
    r.query_file = summary.query_file;
    r.queries_answer_s_total = summary.answer_s_total;
    r.query_time_limit_s = summary.time_limit_s;
    const std::vector<eval::QueryOutcome> outcomes = eval::read_query_outcomes_csv(reading->string());
    for (const eval::QueryOutcome& o : outcomes) {
      r.query_returns.push_back(o.answered ? o.total_return : CellResult::kMissing);
      r.query_clean.push_back(o.clean);
      r.query_answer_s.push_back(o.answer_s);
      r.query_track_rms.push_back(o.track_rms_pos);
    }
    r.query_easy = easy_split(r.scene, outcomes);
  }
  if (fs::exists(with_fallback.summary(cell_dir))) {
    *reading = with_fallback.summary(cell_dir);
    const QueriesSummary summary = read_cell_json(*reading).get<QueriesSummary>();
    CellResult::FallbackQueries fallback;
    if (summary.fallback) {
      fallback.teacher = summary.fallback->teacher;
      fallback.planner_s_total = summary.fallback->planner_s_total;
    }
    *reading = with_fallback.outcomes(cell_dir);
    for (const eval::QueryOutcome& o : eval::read_query_outcomes_csv(reading->string())) {
      fallback.returns.push_back(o.answered ? o.total_return : CellResult::kMissing);
      fallback.clean.push_back(o.clean);
      fallback.answer_s.push_back(o.answer_s);
      fallback.track_rms.push_back(o.track_rms_pos);
    }
    r.fallback = std::move(fallback);
  }
}


CellResult read_cell(const fs::path& root, const fs::path& file, fs::path* reading) {
  *reading = file;
  const CellRecord cell = read_cell_json(file).get<CellRecord>();
  const fs::path cell_dir = file.parent_path();
  CellResult r;
  r.dir = fs::relative(cell_dir, root).string();
  r.method = cell.method;
  r.kind = cell.kind;
  r.name = cell.name;
  r.scene = cell.scene;
  r.scene_ref = cell.scene_ref;
  r.seed = cell.seed;
  r.method_index = cell.method_index;
  r.scene_index = cell.scene_index;
  r.status = cell.status;
  if (cell.ran_on) r.host = cell.ran_on->host;
  if (!rl::environment_kind_traits(r.scene).uav_scene) {
    *reading = cell_dir / kTrainStep;
    r.locomotion = read_locomotion_result(cell_dir / kTrainStep, r.scene);
    return r;
  }
  if (fs::exists(kEvalSummaryFile.in_cell(cell_dir))) {
    *reading = kEvalSummaryFile.in_cell(cell_dir);
    const EvalSummary s = read_cell_json(*reading).get<EvalSummary>();
    r.evaluated = true;
    r.success = s.landed;
    r.collided = s.collided;
    r.total_return = s.total_return;
    r.min_clearance = s.min_clearance;
    r.track_rms_pos = s.track_rms_pos;
    r.track_max_pos = s.track_max_pos;
    r.track_rms_yaw = s.track_rms_yaw;
    r.track_max_yaw = s.track_max_yaw;
    r.saturated_fraction = s.track_saturated_fraction;
    r.tilt_limited_fraction = s.track_tilt_limited_fraction;
    r.track_collided = s.track_collided;
    r.track_reference_collided = s.track_reference_collided;
    r.track_lost = s.track_lost;
    r.vehicle = s.vehicle;
  }
  // How hard the path turns (what a tilt-limited verdict is explained by)
  // and where it goes (what a top view must show).
  const fs::path path = final_path_file(r.kind == "learner").in_cell(cell_dir);
  if (fs::exists(path)) {
    const CsvTable table = CsvTable::read(path.string());
    if (table.has_column(PathColumns::kPsiDot) && table.rows() > 0) {
      r.path_max_yaw_rate = 0.0;
      for (double rate : table.numbers(PathColumns::kPsiDot)) {
        r.path_yaw_rates.push_back(std::abs(rate));
        r.path_max_yaw_rate = std::max(r.path_max_yaw_rate, std::abs(rate));
      }
    }
    auto extent = [&](const char* column) -> std::optional<Range> {
      if (!table.has_column(column) || table.rows() == 0) return std::nullopt;
      const std::vector<double> values = table.numbers(column);
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      return Range{*lo, *hi};
    };
    r.path_x = extent(PathColumns::kX);
    r.path_y = extent(PathColumns::kY);
  }
  read_query_answers(cell_dir, 1, &r, reading);
  if (r.kind == "learner") read_training(cell_dir, &r);
  if (r.kind == "planner" && fs::exists(kPlanRunFile.in_cell(cell_dir))) {
    *reading = kPlanRunFile.in_cell(cell_dir);
    const PlanRunRecord run = read_cell_json(*reading).get<PlanRunRecord>();
    r.planning_time_s = run.planning_time_s;
    r.time_to_first_solution_s = run.time_to_first_solution_s.value_or(CellResult::kMissing);
    if (auto deviation = run.statistics.find("tracking_max_deviation_m"); deviation != run.statistics.end()) {
      r.dubins_max_deviation_m = deviation->second;
    }
    r.plan_status = run.status;
  }
  // The scene's further query files: the cell as if each were its only one.
  for (std::size_t k = 2; fs::exists(queries_step_files(k, false).summary(cell_dir)); ++k) {
    CellResult answers = r;
    answers.further_query_files.clear();
    read_query_answers(cell_dir, k, &answers, reading);
    r.further_query_files.push_back(std::move(answers));
  }
  return r;
}

}  // namespace

std::vector<CellResult> read_suite_results(const std::string& dir) {
  const fs::path root = dir;
  if (!fs::is_directory(root / "cells")) {
    throw InputError(dir + ": not a suite directory (no cells/; run `uavbench suite FILE.yaml --out " + dir + "` first)");
  }
  std::vector<CellResult> results;
  for (const fs::path& file : cell_files(root / "cells")) {
    fs::path reading;
    try {
      results.push_back(read_cell(root, file, &reading));
    } catch (const nlohmann::json::exception& e) {
      // A field of the wrong type: the file is as much at fault as bad JSON.
      throw InputError(reading.string() + ": a field has the wrong type: " + e.what());
    }
  }
  // Tables and figures follow the suite file's order, not the file system's.
  std::stable_sort(results.begin(), results.end(), [](const CellResult& a, const CellResult& b) {
    return std::tie(a.scene_index, a.method_index, a.seed) < std::tie(b.scene_index, b.method_index, b.seed);
  });
  return results;
}

std::vector<FailedCell> read_failed_cells(const std::string& dir) {
  const fs::path root = dir;
  std::vector<FailedCell> failed;
  for (const fs::path& file : cell_files(root / "cells", kCellFailedFile)) {
    std::error_code ec;
    if (fs::exists(kCellRecordFile.in_cell(file.parent_path()), ec)) continue;  // finished since
    FailedCell cell;
    cell.dir = fs::relative(file.parent_path(), root).string();
    try {
      const CellRecord record = nlohmann::json::parse(read_file(file.string())).get<CellRecord>();
      cell.method = record.method;
      cell.scene = record.scene;
      cell.reason = record.reason.value_or("");
    } catch (const nlohmann::json::exception&) {
      cell.reason = "(failed.json is not readable)";
    }
    failed.push_back(std::move(cell));
  }
  return failed;
}

}  // namespace uavbench
