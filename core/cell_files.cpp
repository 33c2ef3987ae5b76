#include "uavbench/core/cell_files.hpp"

#include <cmath>

#include "cell_json_fields.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

using nlohmann::json;

using namespace cell_json;

// --- config.json -----------------------------------------------------------

void to_json(json& j, const CellConfig& config) {
  j = {{"name", config.name}, {"settings", config.settings}};
  if (config.episodes) j["episodes"] = *config.episodes;
  if (config.time_limit_s) j["time_limit_s"] = *config.time_limit_s;
  if (config.steps) j["steps"] = *config.steps;
  if (!config.demonstrations.empty()) j["demonstrations"] = config.demonstrations;
  if (!config.fallback.empty()) j["fallback"] = config.fallback;
  if (config.inputs_digest) j["inputs_digest"] = *config.inputs_digest;
}

void from_json(const json& j, CellConfig& config) {
  config.name = j.at("name").get<std::string>();
  config.settings = j.at("settings").get<std::vector<std::string>>();
  config.episodes = optional_field<int>(j, "episodes");
  config.time_limit_s = optional_field<double>(j, "time_limit_s");
  config.steps = optional_field<std::uint64_t>(j, "steps");
  if (j.contains("demonstrations")) config.demonstrations = j.at("demonstrations").get<std::vector<std::string>>();
  config.inputs_digest = optional_field<std::string>(j, "inputs_digest");
  config.fallback = j.value("fallback", "");
}

// --- cell.json -------------------------------------------------------------

void to_json(json& j, const CellStepRecord& step) {
  j = {{"step", step.step}, {"argv", step.argv}, {"exit_code", step.exit_code}, {"wall_s", step.wall_s}};
  if (step.inputs_digest) j["inputs_digest"] = *step.inputs_digest;
}

void from_json(const json& j, CellStepRecord& step) {
  step.step = j.value("step", "");
  step.argv = j.value("argv", std::vector<std::string>{});
  step.exit_code = j.value("exit_code", 0);
  step.wall_s = j.value("wall_s", 0.0);
  step.inputs_digest = optional_field<std::string>(j, "inputs_digest");
}

void to_json(json& j, const CellPlace& place) {
  j = {{"backend", place.backend}, {"host", place.host}};
  if (place.slurm_job_id) j["slurm_job_id"] = *place.slurm_job_id;
  if (place.slurm_task_id) j["slurm_task_id"] = *place.slurm_task_id;
}

void from_json(const json& j, CellPlace& place) {
  place.backend = j.value("backend", "");
  place.host = j.value("host", "");
  place.slurm_job_id = optional_field<std::string>(j, "slurm_job_id");
  place.slurm_task_id = optional_field<int>(j, "slurm_task_id");
}

void to_json(json& j, const CellRecord& cell) {
  j = {{"method", cell.method},
       {"kind", cell.kind},
       {"name", cell.name},
       {"scene", cell.scene},
       {"scene_ref", cell.scene_ref},
       {"seed", cell.seed},
       {"method_index", cell.method_index},
       {"scene_index", cell.scene_index},
       {"status", cell.status},
       {"resumed_training", cell.resumed_training}};
  if (cell.config) j["config"] = *cell.config;
  if (!cell.steps.empty()) j["steps"] = cell.steps;
  if (cell.reason) j["reason"] = *cell.reason;
  if (cell.ran_on) j["ran_on"] = *cell.ran_on;
}

void from_json(const json& j, CellRecord& cell) {
  cell.method = j.value("method", "");
  cell.kind = j.value("kind", "");
  cell.name = j.value("name", "");
  cell.scene = j.value("scene", "");
  cell.scene_ref = j.value("scene_ref", cell.scene);
  cell.seed = j.value("seed", std::uint64_t{0});
  cell.method_index = j.value("method_index", 0);
  cell.scene_index = j.value("scene_index", 0);
  cell.status = j.value("status", "");
  cell.resumed_training = j.value("resumed_training", false);
  cell.config = optional_field<CellConfig>(j, "config");
  cell.steps = j.value("steps", std::vector<CellStepRecord>{});
  cell.reason = optional_field<std::string>(j, "reason");
  cell.ran_on = optional_field<CellPlace>(j, "ran_on");
}

// --- train/run.json --------------------------------------------------------

void to_json(json& j, const DemonstrationRecord& d) {
  j = {{"source", d.source},
       {"episode_return", d.episode_return},
       {"landed", d.landed},
       {"collided", d.collided},
       {"steps", d.steps}};
  if (d.on_scene) {
    j["on_scene"] = {{"episode_return", d.on_scene->episode_return},
                     {"landed", d.on_scene->landed},
                     {"collided", d.on_scene->collided}};
  }
  if (d.entries > 0) {
    j["entries"] = d.entries;
    j["entries_clean"] = d.entries_clean;
  }
  if (d.planner.empty()) return;
  j["planner"] = d.planner;
  j["planner_settings"] = d.planner_settings.empty() ? json::object() : json(d.planner_settings);
  j["planner_status"] = d.planner_status;
  j["planning_time_s"] = d.planning_time_s;
  j["time_limit_s"] = d.time_limit_s;
  j["planner_seed"] = d.planner_seed;
}

void from_json(const json& j, DemonstrationRecord& d) {
  d.source = j.value("source", "");
  d.episode_return = number(j, "episode_return");
  d.landed = j.value("landed", false);
  d.collided = j.value("collided", false);
  d.steps = j.value("steps", 0);
  if (j.contains("on_scene")) {
    const json& s = j.at("on_scene");
    d.on_scene = DemonstrationRecord::SceneReplay{number(s, "episode_return"), s.value("landed", false),
                                                  s.value("collided", false)};
  }
  d.entries = j.value("entries", 0);
  d.entries_clean = j.value("entries_clean", 0);
  d.planner = j.value("planner", "");
  d.planner_settings = text_map(j, "planner_settings");
  d.planner_status = j.value("planner_status", "");
  d.planning_time_s = number(j, "planning_time_s");
  d.time_limit_s = number(j, "time_limit_s");
  d.planner_seed = j.value("planner_seed", std::uint64_t{0});
}

void to_json(json& j, const TrainRunRecord& run) {
  j = {
      {"command", "train"},
      {"command_line", run.command_line},
      {"status", run.status},
      {"agent", run.agent},
      {"scene", run.scene},
      {"seed", run.seed},
      {"episodes", run.episodes},
      {"episodes_done", run.episodes_done},
      {"threads", run.threads},
      {"config", run.config.empty() ? json::object() : json(run.config)},
      {"versions",
       {{"uavbench", run.versions.uavbench},
        {"eigen", run.versions.eigen},
        {"math_backend", run.versions.math_backend},
        {"compiler", run.versions.compiler},
        {"checkpoint_format", run.versions.checkpoint_format}}},
      {"timings",
       {{"wall_s", run.timings.wall_s},
        {"update_s", run.timings.update_s},
        {"updates", run.timings.updates},
        {"env_steps", run.timings.env_steps},
        {"update_ms_mean", run.timings.update_ms_mean}}},
      {"results",
       {{"training_successes", run.results.training_successes},
        {"evaluations", run.results.evaluations},
        {"evals_landed_last10", run.results.evals_landed_last10},
        {"best_eval_return", run.results.best_eval_return ? json(*run.results.best_eval_return) : json(nullptr)},
        {"best_eval_episode", run.results.best_eval_episode}}},
  };
  json& results = j["results"];
  if (run.results.final_return) results["final_return"] = *run.results.final_return;
  if (run.results.final_success) results["final_success"] = *run.results.final_success;
  if (run.results.final_steps) results["final_steps"] = *run.results.final_steps;
  if (run.results.final_collided) results["final_collided"] = *run.results.final_collided;
  if (run.divergence) j["divergence"] = *run.divergence;
  if (!run.demonstrations.empty()) j["demonstrations"] = run.demonstrations;
  if (run.locomotion) {
    const TrainRunRecord::Locomotion& l = *run.locomotion;
    const auto optional = [](const std::optional<double>& value) { return value ? json(*value) : json(nullptr); };
    j["locomotion"] = {{"target_steps", l.target_steps},
                       {"steps_done", l.steps_done},
                       {"eval_episodes", l.eval_episodes},
                       {"final_eval_return", optional(l.final_eval_return)},
                       {"final_eval_std", optional(l.final_eval_std)},
                       {"best_eval_return", optional(l.best_eval_return)},
                       {"best_eval_steps", l.best_eval_steps},
                       {"final_velocity_error", optional(l.final_velocity_error)},
                       {"env_s", l.env_s},
                       {"her_relabels", l.her_relabels}};
  }
}

void from_json(const json& j, TrainRunRecord& run) {
  run.episodes = j.at("episodes").get<int>();
  run.episodes_done = j.at("episodes_done").get<int>();
  run.timings.wall_s = j.at("timings").at("wall_s").get<double>();
  run.command_line = j.value("command_line", "");
  run.status = j.value("status", "");
  run.agent = j.value("agent", "");
  run.scene = j.value("scene", "");
  run.seed = j.value("seed", std::uint64_t{0});
  run.threads = j.value("threads", 1);
  run.config = text_map(j, "config");
  const json versions = j.value("versions", json::object());
  run.versions.uavbench = versions.value("uavbench", "");
  run.versions.eigen = versions.value("eigen", "");
  run.versions.math_backend = versions.value("math_backend", "");
  run.versions.compiler = versions.value("compiler", "");
  run.versions.checkpoint_format = versions.value("checkpoint_format", std::uint32_t{0});
  const json& timings = j.at("timings");
  run.timings.update_s = timings.value("update_s", 0.0);
  run.timings.updates = timings.value("updates", std::uint64_t{0});
  run.timings.env_steps = timings.value("env_steps", std::uint64_t{0});
  run.timings.update_ms_mean = timings.value("update_ms_mean", 0.0);
  const json results = j.value("results", json::object());
  run.results.training_successes = results.value("training_successes", 0);
  run.results.evaluations = results.value("evaluations", std::uint64_t{0});
  run.results.evals_landed_last10 = results.value("evals_landed_last10", 0);
  run.results.best_eval_return = optional_field<double>(results, "best_eval_return");
  run.results.best_eval_episode = results.value("best_eval_episode", -1);
  run.results.final_return = optional_field<double>(results, "final_return");
  run.results.final_success = optional_field<bool>(results, "final_success");
  run.results.final_steps = optional_field<int>(results, "final_steps");
  run.results.final_collided = optional_field<bool>(results, "final_collided");
  run.divergence = optional_field<std::string>(j, "divergence");
  if (j.contains("demonstrations")) run.demonstrations = j.at("demonstrations").get<std::vector<DemonstrationRecord>>();
  if (j.contains("locomotion")) {
    const json& l = j.at("locomotion");
    TrainRunRecord::Locomotion locomotion;
    locomotion.target_steps = l.at("target_steps").get<std::uint64_t>();
    locomotion.steps_done = l.at("steps_done").get<std::uint64_t>();
    locomotion.eval_episodes = l.value("eval_episodes", 0);
    locomotion.final_eval_return = optional_field<double>(l, "final_eval_return");
    locomotion.final_eval_std = optional_field<double>(l, "final_eval_std");
    locomotion.best_eval_return = optional_field<double>(l, "best_eval_return");
    locomotion.best_eval_steps = l.value("best_eval_steps", std::uint64_t{0});
    locomotion.final_velocity_error = optional_field<double>(l, "final_velocity_error");
    locomotion.env_s = l.value("env_s", 0.0);
    locomotion.her_relabels = l.value("her_relabels", false);
    run.locomotion = locomotion;
  }
}

std::string cell_file_text(const json& record) { return record.dump(2) + "\n"; }

json read_cell_json(const std::filesystem::path& file) {
  try {
    return json::parse(read_file(file.string()));
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not valid JSON: " + e.what());
  }
}

template <typename Record>
Record read_cell_record(const std::filesystem::path& file) {
  const json j = read_cell_json(file);
  try {
    return j.get<Record>();
  } catch (const json::exception& e) {
    // A field of the wrong type: the file is as much at fault as bad JSON.
    throw InputError(file.string() + ": a field has the wrong type: " + e.what());
  }
}

template CellConfig read_cell_record<CellConfig>(const std::filesystem::path&);
template CellRecord read_cell_record<CellRecord>(const std::filesystem::path&);
template TrainRunRecord read_cell_record<TrainRunRecord>(const std::filesystem::path&);
template PlanRunRecord read_cell_record<PlanRunRecord>(const std::filesystem::path&);
template EvalSummary read_cell_record<EvalSummary>(const std::filesystem::path&);
template QueriesSummary read_cell_record<QueriesSummary>(const std::filesystem::path&);

}  // namespace uavbench
