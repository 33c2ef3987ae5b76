// The records of what a path scored: plan/run.json, eval/summary.json,
// queries/queries.json (cell_files.hpp).
#include <cmath>

#include "cell_json_fields.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/wilson_interval.hpp"

namespace uavbench {

using nlohmann::json;
using namespace cell_json;

// --- plan/run.json ---------------------------------------------------------

void to_json(json& j, const ReplayScore& score) {
  j = {{"return", score.total_return},
       {"landed", score.landed},
       {"clean", score.landed && !score.collided},
       {"collided", score.collided},
       {"collision_steps", score.collision_steps},
       {"steps", score.steps},
       {"min_clearance", score.min_clearance},
       {"max_state_difference", score.max_state_difference}};
}

void from_json(const json& j, ReplayScore& score) {
  score.total_return = number(j, "return");
  score.landed = renamed_flag(j, "landed", "success");
  score.collided = j.value("collided", false);
  score.collision_steps = j.value("collision_steps", 0);
  score.steps = j.value("steps", 0);
  score.min_clearance = distance(j, "min_clearance");
  score.max_state_difference = distance(j, "max_state_difference");
}

void to_json(json& j, const PlanRunRecord& run) {
  j = {{"command", "plan"},
       {"planner", run.planner},
       {"scene", run.scene},
       {"scene_source", run.scene_source},
       {"seed", run.seed},
       {"time_limit_s", run.time_limit_s},
       {"settings", run.settings.empty() ? json::object() : json(run.settings)},
       {"status", run.status},
       {"message", run.message},
       {"planning_time_s", run.planning_time_s},
       {"time_to_first_solution_s", run.time_to_first_solution_s ? json(*run.time_to_first_solution_s) : json(nullptr)},
       {"statistics", run.statistics.empty() ? json::object() : json(run.statistics)},
       {"uavbench_version", run.uavbench_version}};
  if (run.replay) j["replay"] = *run.replay;
}

void from_json(const json& j, PlanRunRecord& run) {
  run.planner = j.value("planner", "");
  run.scene = j.value("scene", "");
  run.scene_source = j.value("scene_source", "");
  run.seed = j.value("seed", std::uint64_t{0});
  run.time_limit_s = number(j, "time_limit_s");
  run.settings = text_map(j, "settings");
  // A status of another type (older formats) reads as unknown.
  run.status = j.contains("status") && j["status"].is_string() ? j["status"].get<std::string>() : "";
  run.message = j.value("message", "");
  run.planning_time_s = number(j, "planning_time_s");
  run.time_to_first_solution_s = optional_field<double>(j, "time_to_first_solution_s");
  run.statistics.clear();
  if (j.contains("statistics") && j["statistics"].is_object()) {
    for (const auto& [key, value] : j["statistics"].items()) {
      run.statistics[key] = value.is_number() ? value.get<double>() : kNotMeasured;  // null: not finite
    }
  }
  run.uavbench_version = j.value("uavbench_version", "");
  run.replay = optional_field<ReplayScore>(j, "replay");
}

// --- eval/summary.json -----------------------------------------------------

void to_json(json& j, const EvalEpisode& episode) {
  j = {{"seed", episode.seed ? json(*episode.seed) : json(nullptr)},
       {"return", episode.total_return},
       {"landed", episode.landed},
       {"clean", episode.clean()},
       {"collided", episode.collided},
       {"steps", episode.steps}};
}

void from_json(const json& j, EvalEpisode& episode) {
  episode.seed = optional_field<std::uint64_t>(j, "seed");
  episode.total_return = number(j, "return");
  episode.landed = renamed_flag(j, "landed", "success");
  episode.collided = j.value("collided", false);
  episode.steps = j.value("steps", 0);
}

namespace {

json locomotion_json(const LocomotionEvalSummary& l) {
  json j = {{"agent", l.agent},
            {"seed", l.seed},
            {"episodes", l.episodes},
            {"max_episode_steps", l.max_episode_steps},
            {"mean_return", l.mean_return},
            {"std_return", l.std_return},
            {"min_return", l.min_return},
            {"max_return", l.max_return},
            {"mean_steps", l.mean_steps},
            {"terminated_episodes", l.terminated_episodes}};
  if (l.velocity_error) j["velocity_error"] = *l.velocity_error;
  return j;
}

LocomotionEvalSummary locomotion_from_json(const json& j) {
  LocomotionEvalSummary l;
  l.agent = j.value("agent", "");
  l.seed = j.value("seed", std::uint64_t{0});
  l.episodes = j.value("episodes", 0);
  l.max_episode_steps = j.value("max_episode_steps", 0);
  l.mean_return = number(j, "mean_return");
  l.std_return = number(j, "std_return");
  l.min_return = number(j, "min_return");
  l.max_return = number(j, "max_return");
  l.mean_steps = number(j, "mean_steps");
  l.terminated_episodes = j.value("terminated_episodes", 0);
  l.velocity_error = optional_field<double>(j, "velocity_error");
  return l;
}

// [low, high] of clean of queries; null bounds without queries.
json interval_json(int clean, int queries) {
  const RateInterval ci = wilson_interval(clean, queries);
  return json::array({ci.low, ci.high});
}

json clean_count_json(const CleanCount& c) {
  return {{"queries", c.queries},
          {"clean", c.clean},
          {"clean_rate", c.queries ? static_cast<double>(c.clean) / c.queries : kNotMeasured},
          {"clean_rate_ci95", interval_json(c.clean, c.queries)}};
}

// A MuJoCo evaluation written before the block: its keys at the top level,
// "episodes" the count where a UAV summary has its list.
bool is_flat_locomotion_summary(const json& j) { return j.contains("agent") && j.value("episodes", json()).is_number(); }

}  // namespace

void to_json(json& j, const EvalSummary& s) {
  j = json::object();
  j["scene"] = s.scene;
  j["source"] = s.source;
  if (s.locomotion) {
    j["locomotion"] = locomotion_json(*s.locomotion);
    return;
  }
  j["return"] = s.total_return;
  j["steps"] = s.steps;
  j["landed"] = s.landed;
  j["clean"] = s.clean();
  j["collided"] = s.collided;
  j["collision_steps"] = s.collision_steps;
  j["min_clearance"] = s.min_clearance;
  j["replay_mismatch"] = s.replay_mismatch;
  j["track_rms_pos"] = s.track_rms_pos;
  j["track_max_pos"] = s.track_max_pos;
  j["track_rms_yaw"] = s.track_rms_yaw;
  j["track_max_yaw"] = s.track_max_yaw;
  j["track_saturated_fraction"] = s.track_saturated_fraction;
  j["track_tilt_limited_fraction"] = s.track_tilt_limited_fraction;
  j["track_max_tilt_deg"] = s.track_max_tilt_deg;
  j["track_collided"] = s.track_collided;
  j["track_collision_ticks"] = s.track_collision_ticks;
  j["track_min_clearance"] = s.track_min_clearance;
  j["track_reference_collided"] = s.track_reference_collided;
  j["track_reference_min_clearance"] = s.track_reference_min_clearance;
  j["track_lost"] = s.track_lost;
  j["track_duration_s"] = s.track_duration_s;
  j["track_mode"] = s.track_mode;
  j["track_wall_s"] = s.track_wall_s;
  j["vehicle"] = s.vehicle;
  if (!s.episodes.empty()) {
    j["episodes"] = s.episodes;
    j["landed_rate"] = s.landed_rate;
    j["clean_rate"] = s.clean_rate;
    j["mean_return"] = s.mean_return;
  }
}

void from_json(const json& j, EvalSummary& s) {
  s.scene = j.value("scene", "");
  s.source = j.value("source", "");
  if (j.contains("locomotion") || is_flat_locomotion_summary(j)) {
    s.locomotion = locomotion_from_json(j.contains("locomotion") ? j.at("locomotion") : j);
    return;
  }
  s.total_return = number(j, "return");
  s.steps = j.value("steps", 0);
  s.landed = renamed_flag(j, "landed", "success");
  s.collided = j.value("collided", false);
  s.collision_steps = j.value("collision_steps", 0);
  s.min_clearance = distance(j, "min_clearance");
  s.replay_mismatch = distance(j, "replay_mismatch");
  s.track_rms_pos = number(j, "track_rms_pos");
  s.track_max_pos = number(j, "track_max_pos");
  s.track_rms_yaw = number(j, "track_rms_yaw");
  s.track_max_yaw = number(j, "track_max_yaw");
  s.track_saturated_fraction = number(j, "track_saturated_fraction");
  s.track_tilt_limited_fraction = number(j, "track_tilt_limited_fraction");
  s.track_max_tilt_deg = number(j, "track_max_tilt_deg");
  s.track_collided = j.value("track_collided", false);
  s.track_collision_ticks = j.value("track_collision_ticks", 0);
  s.track_min_clearance = distance(j, "track_min_clearance");
  s.track_reference_collided = j.value("track_reference_collided", false);
  s.track_reference_min_clearance = distance(j, "track_reference_min_clearance");
  s.track_lost = j.value("track_lost", false);
  s.track_duration_s = number(j, "track_duration_s");
  s.track_mode = j.value("track_mode", "");
  s.track_wall_s = number(j, "track_wall_s");
  s.vehicle = j.value("vehicle", "");
  s.episodes = j.value("episodes", std::vector<EvalEpisode>{});
  s.landed_rate = number(j, j.contains("landed_rate") ? "landed_rate" : "success_rate");
  s.clean_rate = number(j, "clean_rate");
  if (!j.contains("clean_rate") && !s.episodes.empty()) {  // written before clean_rate was
    double clean = 0;
    for (const EvalEpisode& e : s.episodes) clean += e.clean() ? 1 : 0;
    s.clean_rate = clean / static_cast<double>(s.episodes.size());
  }
  s.mean_return = number(j, "mean_return");
}

void to_json(json& j, const QueriesSummary& s) {
  j = json::object();
  j["scene"] = s.scene;
  j["query_file"] = s.query_file;
  j["method"] = s.method;
  j["source"] = s.source;
  if (s.method == "planner") j["time_limit_s"] = s.time_limit_s;
  j["queries"] = s.queries;
  j["answered"] = s.answered;
  j["landed"] = s.landed;
  j["clean"] = s.clean;
  j["clean_rate"] = s.clean_rate;
  j["mean_return"] = s.mean_return;
  j["answer_s_median"] = s.answer_s_median;
  j["answer_s_p95"] = s.answer_s_p95;
  j["answer_s_total"] = s.answer_s_total;
  j["track_rms_pos_mean"] = s.track_rms_pos_mean;
  j["track_lost"] = s.track_lost;
  j["vehicle"] = s.vehicle;
  j["clean_rate_ci95"] = interval_json(s.clean, s.queries);
  if (s.easy) j["easy"] = clean_count_json(*s.easy);
  if (s.hard) j["hard"] = clean_count_json(*s.hard);
  if (s.fallback) {
    const QueriesFallback& f = *s.fallback;
    j["fallback"] = {{"teacher", f.teacher},
                     {"policy_clean", f.policy_clean},
                     {"policy_clean_rate", s.queries ? static_cast<double>(f.policy_clean) / s.queries : kNotMeasured},
                     {"policy_clean_rate_ci95", interval_json(f.policy_clean, s.queries)},
                     {"asked", f.asked},
                     {"planner_clean", f.planner_clean},
                     {"planner_s_total", f.planner_s_total},
                     {"planner_s_median", f.planner_s_median}};
  }
}

void from_json(const json& j, QueriesSummary& s) {
  s.scene = j.value("scene", "");
  s.query_file = j.value("query_file", "");
  s.method = j.value("method", "");
  s.source = j.value("source", "");
  s.time_limit_s = number(j, "time_limit_s");
  s.queries = j.at("queries").get<int>();
  s.answered = j.value("answered", 0);
  s.landed = j.value("landed", 0);
  s.clean = j.value("clean", 0);
  s.clean_rate = number(j, "clean_rate");
  s.mean_return = number(j, "mean_return");
  s.answer_s_median = number(j, "answer_s_median");
  s.answer_s_p95 = number(j, "answer_s_p95");
  s.answer_s_total = number(j, "answer_s_total");
  s.track_rms_pos_mean = number(j, "track_rms_pos_mean");
  s.track_lost = j.value("track_lost", 0);
  s.vehicle = j.value("vehicle", "");
  const auto clean_count = [&](const char* key) -> std::optional<CleanCount> {
    if (!j.contains(key)) return std::nullopt;
    return CleanCount{j.at(key).at("queries").get<int>(), j.at(key).at("clean").get<int>()};
  };
  s.easy = clean_count("easy");
  s.hard = clean_count("hard");
  if (j.contains("fallback")) {
    const json& f = j.at("fallback");
    s.fallback = QueriesFallback{f.value("teacher", ""), f.value("policy_clean", 0), f.value("asked", 0),
                                 f.value("planner_clean", 0), number(f, "planner_s_total"), number(f, "planner_s_median")};
  }
}

}  // namespace uavbench
