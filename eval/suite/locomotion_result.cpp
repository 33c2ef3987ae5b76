#include "uavbench/eval/suite/locomotion_result.hpp"

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"

namespace uavbench {

namespace fs = std::filesystem;

namespace {

std::uint64_t env_steps(const CsvTable& table, std::size_t row) {
  // evals.csv or curve.csv: both name the column alike.
  const double steps = table.number(row, LocomotionEvalsColumns::kEnvSteps);
  if (!(steps >= 0.0 && steps <= 1e15)) {
    throw InputError(table.origin() + ":" + std::to_string(table.line_number(row)) + ": env_steps " +
                     format_double(steps) + " is not a step count");
  }
  return static_cast<std::uint64_t>(steps);
}

}  // namespace

LocomotionCellResult read_locomotion_result(const fs::path& train, const std::string& scene) {
  LocomotionCellResult r;
  const rl::LocomotionScene parsed = rl::parse_locomotion_scene(scene);
  r.task = parsed.task;
  r.velocity_goal = parsed.velocity_goal;
  const fs::path run_file = kTrainRunFile.in_out(train);
  if (fs::exists(run_file)) {
    TrainRunRecord run;
    try {
      run = nlohmann::json::parse(read_file(run_file.string())).get<TrainRunRecord>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(run_file.string() + ": not a training run record: " + e.what());
    }
    if (!run.locomotion) throw InputError(run_file.string() + ": no 'locomotion' block, so not a MuJoCo run");
    const TrainRunRecord::Locomotion& l = *run.locomotion;
    r.status = run.status;
    r.target_steps = l.target_steps;
    r.steps_done = l.steps_done;
    r.episodes = run.episodes_done;
    r.eval_episodes = l.eval_episodes;
    r.final_return = l.final_eval_return.value_or(LocomotionCellResult::kMissing);
    r.final_return_std = l.final_eval_std.value_or(LocomotionCellResult::kMissing);
    r.best_return = l.best_eval_return.value_or(LocomotionCellResult::kMissing);
    r.best_steps = l.best_eval_steps;
    r.final_velocity_error = l.final_velocity_error.value_or(LocomotionCellResult::kMissing);
    r.wall_s = run.timings.wall_s;
    r.env_s = l.env_s;
    r.update_s = run.timings.update_s;
    r.updates = run.timings.updates;
    r.update_ms = run.timings.update_ms_mean;
  }
  const fs::path evals_file = kTrainEvalsFile.in_out(train);
  if (fs::exists(evals_file)) {
    const CsvTable evals = CsvTable::read(evals_file.string());
    using C = LocomotionEvalsColumns;
    const bool goals = evals.has_column(C::kVelocityError);
    for (std::size_t i = 0; i < evals.rows(); ++i) {
      LocomotionCellResult::Evaluation e;
      e.env_steps = env_steps(evals, i);
      e.mean_return = evals.number(i, C::kMeanReturn);
      e.mean_steps = evals.number(i, C::kMeanSteps);
      if (goals) e.velocity_error = evals.number(i, C::kVelocityError);
      r.evaluations.push_back(e);
    }
  }
  const fs::path curve_file = kTrainCurveFile.in_out(train);
  if (r.velocity_goal && fs::exists(curve_file)) {
    const CsvTable curve = CsvTable::read(curve_file.string());
    using C = LocomotionCurveColumns;
    for (std::size_t i = 0; i < curve.rows(); ++i) {
      LocomotionCellResult::GoalEpisode e;
      e.env_steps = env_steps(curve, i);
      e.goal = curve.number(i, C::kGoal);
      e.mean_velocity = curve.number(i, C::kMeanVelocity);
      e.terminated = curve.number(i, C::kTerminated) != 0.0;
      r.goal_episodes.push_back(e);
    }
  }
  return r;
}

}  // namespace uavbench
