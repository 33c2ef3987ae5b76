#include "uavbench/eval/queries/query_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/eval/tracking/path_reference.hpp"

namespace uavbench::eval {

QueryScorer::QueryScorer(const Scene& scene, const VehicleConfig& vehicle)
    : scene_(scene), world_(scene), tracker_(vehicle.hexarotor, vehicle.tracker) {}

QueryOutcome QueryScorer::score(const Query& query, const QueryAnswer& answer, Path* flown) const {
  QueryOutcome outcome;
  outcome.query = query.id;
  outcome.start = query.start;
  outcome.goal = query.goal;
  outcome.status = answer.status;
  outcome.answer_s = answer.answer_s;
  outcome.source = answer.source;
  outcome.policy_s = answer.policy_s;
  outcome.fallback_s = answer.fallback_s;
  if (answer.path.empty()) return outcome;
  const Scene fixed = scene_for_query(scene_, query);
  check_path_for_scene(answer.path, fixed, "query " + std::to_string(query.id) + "'s answer");
  const Flight flight = replay(fixed, answer.path);
  outcome.answered = true;
  outcome.landed = flight.success;
  outcome.collided = flight.collided;
  outcome.clean = flight.success && !flight.collided;
  outcome.total_return = flight.total_return;
  outcome.steps = flight.steps;
  outcome.min_clearance = flight.min_clearance;
  if (flight.path.size() >= 2) {
    TrackingResult tracking;
    tracker_.track(PathReference(flight.path), &world_, &tracking);
    outcome.track_rms_pos = tracking.rms_position_error;
    outcome.track_max_pos = tracking.max_position_error;
    outcome.track_lost = tracking.lost;
  }
  if (flown) *flown = flight.path;
  return outcome;
}

QueryRun answer_queries(const QueryScorer& scorer, const std::vector<Query>& queries,
                        const std::function<QueryAnswer(const Query&)>& answer, const std::string& who, int progress_every) {
  QueryRun run;
  int clean = 0;
  for (const Query& query : queries) {
    Path flown;
    run.outcomes.push_back(scorer.score(query, answer(query), &flown));
    clean += run.outcomes.back().clean ? 1 : 0;
    if (!flown.empty()) run.paths.emplace_back(query.id, std::move(flown));
    const int done = static_cast<int>(run.outcomes.size());
    if (done % progress_every == 0 || done == static_cast<int>(queries.size())) {
      std::cerr << who << ": " << done << "/" << queries.size() << " queries, " << clean << " clean landings\n";
    }
  }
  return run;
}

double quantile(std::vector<double> values, double q) {
  std::erase_if(values, [](double v) { return std::isnan(v); });
  if (values.empty()) return kNotMeasured;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

QueriesSummary summarise_queries(const std::vector<QueryOutcome>& outcomes, const std::vector<bool>* easy) {
  QueriesSummary s;
  s.queries = static_cast<int>(outcomes.size());
  std::vector<double> times, returns, tracking;
  for (const QueryOutcome& o : outcomes) {
    times.push_back(o.answer_s);
    if (!o.answered) continue;
    ++s.answered;
    s.landed += o.landed ? 1 : 0;
    s.clean += o.clean ? 1 : 0;
    s.track_lost += o.track_lost ? 1 : 0;
    returns.push_back(o.total_return);
    tracking.push_back(o.track_rms_pos);
  }
  auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    int n = 0;
    for (double x : v) {
      if (std::isnan(x)) continue;
      sum += x;
      ++n;
    }
    return n ? sum / n : kNotMeasured;
  };
  s.clean_rate = s.queries ? static_cast<double>(s.clean) / s.queries : kNotMeasured;
  s.mean_return = mean(returns);
  s.answer_s_median = quantile(times, 0.5);
  s.answer_s_p95 = quantile(times, 0.95);
  s.answer_s_total = 0.0;
  for (double t : times) s.answer_s_total += std::isnan(t) ? 0.0 : t;
  s.track_rms_pos_mean = mean(tracking);
  if (easy) {
    s.easy.emplace();
    s.hard.emplace();
    for (std::size_t q = 0; q < outcomes.size() && q < easy->size(); ++q) {
      CleanCount& part = (*easy)[q] ? *s.easy : *s.hard;
      ++part.queries;
      part.clean += outcomes[q].clean ? 1 : 0;
    }
  }
  if (std::any_of(outcomes.begin(), outcomes.end(), [](const QueryOutcome& o) { return !o.source.empty(); })) {
    QueriesFallback f;
    std::vector<double> planner_s;
    for (const QueryOutcome& o : outcomes) {
      if (std::isnan(o.fallback_s)) {
        f.policy_clean += o.clean ? 1 : 0;
        continue;
      }
      ++f.asked;
      f.planner_clean += o.clean && o.source != kPolicySource ? 1 : 0;
      planner_s.push_back(o.fallback_s);
    }
    f.planner_s_total = 0.0;
    for (double t : planner_s) f.planner_s_total += t;
    f.planner_s_median = quantile(planner_s, 0.5);
    s.fallback = f;
  }
  return s;
}

namespace {

const char* const kOutcomeColumns[] = {"query",    "x",        "y",        "psi",           "goal_x",
                                       "goal_y",   "status",   "answered", "landed",        "clean",
                                       "collided", "return",   "steps",    "min_clearance", "answer_s",
                                       "track_rms_pos", "track_max_pos", "track_lost"};
// After them, only when eval --fallback wrote the file.
const char* const kFallbackColumns[] = {"source", "policy_s", "fallback_s"};

// Blank: not measured; "inf": no obstacle to be near.
std::string field(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_double(v);
}

bool flag(const CsvTable& table, std::size_t row, const char* column) {
  const std::string& text = table.text(row, column);
  if (text != "0" && text != "1") {
    throw InputError(table.origin() + ":" + std::to_string(table.line_number(row)) + ": column '" + column +
                     "' must be 0 or 1, got '" + text + "'");
  }
  return text == "1";
}

double measured(const CsvTable& table, std::size_t row, const char* column) {
  const std::string& text = table.text(row, column);
  if (text == "inf") return INFINITY;
  return table.number_or_blank(row, column).value_or(kNotMeasured);
}

}  // namespace

std::string query_outcomes_csv(const std::vector<QueryOutcome>& outcomes) {
  const bool fallback =
      std::any_of(outcomes.begin(), outcomes.end(), [](const QueryOutcome& o) { return !o.source.empty(); });
  std::string text;
  for (const char* column : kOutcomeColumns) text += std::string(text.empty() ? "" : ",") + column;
  if (fallback) {
    for (const char* column : kFallbackColumns) text += std::string(",") + column;
  }
  text += '\n';
  for (const QueryOutcome& o : outcomes) {
    text += std::to_string(o.query) + ',' + field(o.start.x) + ',' + field(o.start.y) + ',' + field(o.start.psi) + ',' +
            field(o.goal.x) + ',' + field(o.goal.y) + ',' + o.status + ',' + (o.answered ? "1" : "0") + ',' + (o.landed ? "1" : "0") +
            ',' + (o.clean ? "1" : "0") + ',' + (o.collided ? "1" : "0") + ',' + field(o.total_return) + ',' +
            std::to_string(o.steps) + ',' + field(o.min_clearance) + ',' + field(o.answer_s) + ',' +
            field(o.track_rms_pos) + ',' + field(o.track_max_pos) + ',' + (o.track_lost ? "1" : "0");
    if (fallback) text += ',' + o.source + ',' + field(o.policy_s) + ',' + field(o.fallback_s);
    text += '\n';
  }
  return text;
}

std::vector<QueryOutcome> read_query_outcomes_csv(const std::string& file) {
  const CsvTable table = CsvTable::read(file);
  for (const char* column : kOutcomeColumns) {
    if (!table.has_column(column)) throw InputError(file + ":1: missing column '" + column + "'");
  }
  std::vector<QueryOutcome> outcomes;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    QueryOutcome o;
    o.query = static_cast<int>(table.number(row, "query"));
    o.start.x = table.number(row, "x");
    o.start.y = table.number(row, "y");
    o.start.psi = table.number(row, "psi");
    o.goal = {table.number(row, "goal_x"), table.number(row, "goal_y")};
    o.status = table.text(row, "status");
    o.answered = flag(table, row, "answered");
    o.landed = flag(table, row, "landed");
    o.clean = flag(table, row, "clean");
    o.collided = flag(table, row, "collided");
    o.total_return = measured(table, row, "return");
    o.steps = static_cast<int>(table.number(row, "steps"));
    o.min_clearance = measured(table, row, "min_clearance");
    o.answer_s = measured(table, row, "answer_s");
    o.track_rms_pos = measured(table, row, "track_rms_pos");
    o.track_max_pos = measured(table, row, "track_max_pos");
    o.track_lost = flag(table, row, "track_lost");
    if (table.has_column("source")) {
      o.source = table.text(row, "source");
      o.policy_s = measured(table, row, "policy_s");
      o.fallback_s = measured(table, row, "fallback_s");
    }
    outcomes.push_back(o);
  }
  return outcomes;
}

std::string query_paths_csv(const std::vector<std::pair<int, Path>>& paths) {
  std::string text = "query,t,x,y,z,psi,psi_dot,tau\n";
  for (const auto& [query, path] : paths) {
    const std::string rows = path_csv(path);
    // path_csv's rows after its header, each prefixed with the query.
    std::size_t line = rows.find('\n') + 1;
    while (line < rows.size()) {
      const std::size_t end = rows.find('\n', line);
      text += std::to_string(query) + ',' + rows.substr(line, end - line + 1);
      line = end + 1;
    }
  }
  return text;
}

void write_query_results(const std::filesystem::path& out, const QueriesSummary& summary,
                         const std::vector<QueryOutcome>& outcomes, const std::vector<std::pair<int, Path>>& paths) {
  FileBatch batch;
  batch.add(kQueriesOutcomesFile.in_out(out).string(), query_outcomes_csv(outcomes));
  batch.add(kQueriesPathsFile.in_out(out).string(), query_paths_csv(paths));
  batch.add(kQueriesSummaryFile.in_out(out).string(), cell_file_text(nlohmann::json(summary)));
  batch.commit();
}

}  // namespace uavbench::eval
