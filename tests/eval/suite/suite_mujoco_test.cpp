// MuJoCo tasks in a suite (docs/suites.md, "MuJoCo tasks"; docs/mujoco.md,
// "In suites and reports"): a learner's cell on a task beside a planner's on
// a UAV scene, run end to end through the `uavbench` program, resumed from a
// checkpoint, and reported with the numbers its files hold.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/cell_runner.hpp"
#include "uavbench/eval/suite/cell_steps.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

// A tiny SAC on the Hopper: three evaluations of two episodes in 600 steps.
constexpr const char* kSettings =
    "hidden_units: 16, batch_size: 16, warmup_steps: 100, eval_every_steps: 200, eval_episodes: 2, max_episode_steps: 100";
const std::string kSuite = std::string(R"(name: mixed
scenes: [env1, mujoco:hopper]
seeds: [1]
learners:
  - {agent: sac, steps: 600, scenes: [mujoco:hopper], set: {)") + kSettings + R"(}}
planners:
  - {planner: nlopt-slsqp, time_limit: 1}
)";
constexpr const char* kCell = "cells/sac/mujoco-hopper/seed-1";

// Every column of a CSV but `skipped` (a measured time), row by row.
std::string without_column(const std::string& file, const std::string& skipped) {
  const CsvTable table = CsvTable::read(file);
  std::string text;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    for (const std::string& column : table.columns()) {
      if (column != skipped) text += format_double(table.number(row, column)) + ",";
    }
    text += "\n";
  }
  return text;
}

TEST(SuiteMujocoTest, ALearnerCellOnAMujocoTaskRunsBesideAUavCellAndIsReported) {
  TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const std::string out = dir.file("out");
  const CliRun r = run_cli("suite " + suite + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("2 cells (2 methods x 2 scenes x 1 seed, some methods on fewer scenes, planners skip the MuJoCo scenes)"),
            std::string::npos)
      << r.err;

  // One step, train, with --steps; nothing to replay, track or plan.
  const fs::path cell = fs::path(out) / kCell;
  const auto record = nlohmann::json::parse(read_file((cell / "cell.json").string())).get<CellRecord>();
  EXPECT_EQ(record.status, "finished");
  ASSERT_EQ(record.steps.size(), 1u);
  EXPECT_EQ(record.steps[0].step, "train");
  const std::vector<std::string>& argv = record.steps[0].argv;
  EXPECT_NE(std::find(argv.begin(), argv.end(), "--steps"), argv.end());
  EXPECT_EQ(std::find(argv.begin(), argv.end(), "--episodes"), argv.end());
  EXPECT_FALSE(fs::exists(cell / "eval"));
  EXPECT_FALSE(fs::exists(cell / "train" / "path.csv"));
  const auto config = nlohmann::json::parse(read_file((cell / "config.json").string())).get<CellConfig>();
  EXPECT_EQ(config.steps, std::optional<std::uint64_t>(600));
  EXPECT_FALSE(config.episodes.has_value());
  EXPECT_TRUE(fs::exists(fs::path(out) / "cells/nlopt-slsqp/env1/seed-1/eval/summary.json"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "cells/nlopt-slsqp/mujoco-hopper"));

  // The report: the MuJoCo section with the run's own numbers; the UAV
  // tables without the MuJoCo cell.
  const auto run = nlohmann::json::parse(read_file((cell / "train" / "run.json").string())).get<TrainRunRecord>();
  ASSERT_TRUE(run.locomotion && run.locomotion->final_eval_return && run.locomotion->best_eval_return);
  const std::string report = read_file(out + "/report.md");
  EXPECT_NE(report.find("## MuJoCo locomotion"), std::string::npos) << report;
  EXPECT_NE(report.find("Fig. 3"), std::string::npos);
  const CsvTable table = CsvTable::read(out + "/tables/locomotion.csv");
  ASSERT_EQ(table.rows(), 1u);
  EXPECT_EQ(table.text(0, "scene"), "mujoco:hopper");
  EXPECT_EQ(table.number(0, "steps_min"), static_cast<double>(run.locomotion->steps_done));
  EXPECT_EQ(table.number(0, "final_return_mean"), *run.locomotion->final_eval_return);
  EXPECT_EQ(table.number(0, "best_return_mean"), *run.locomotion->best_eval_return);
  EXPECT_EQ(table.number(0, "zoo_sac_1m"), 2325.547);
  EXPECT_NEAR(table.number(0, "percent_of_zoo"), 100.0 * *run.locomotion->final_eval_return / 2325.547, 1e-9);
  const CsvTable evals = CsvTable::read((cell / "train" / "evals.csv").string());
  EXPECT_EQ(table.number(0, "final_episode_steps_mean"), evals.number(evals.rows() - 1, "mean_steps"));
  const std::string row = "| mujoco:hopper | sac | 1 | " + std::to_string(run.locomotion->steps_done) + " | ";
  EXPECT_NE(report.find(row), std::string::npos) << report;
  const CsvTable time = CsvTable::read(out + "/tables/locomotion_time.csv");
  ASSERT_EQ(time.rows(), 1u);
  EXPECT_EQ(time.number(0, "hours_mean"), run.timings.wall_s / 3600.0);
  EXPECT_EQ(time.number(0, "updates_mean"), static_cast<double>(run.timings.updates));
  EXPECT_EQ(time.number(0, "paper_hours"), 5.08);
  EXPECT_EQ(time.text(0, "machine"), "this machine");
  EXPECT_EQ(CsvTable::read(out + "/tables/comparison.csv").rows(), 1u);  // the planner on env1
  EXPECT_EQ(CsvTable::read(out + "/tables/curves.csv").rows(), 0u);
  for (const char* extension : {".png", ".svg"}) {
    const fs::path figure = fs::path(out) / "figures" / (std::string("locomotion_mujoco-hopper") + extension);
    ASSERT_TRUE(fs::exists(figure)) << figure;
    EXPECT_GT(fs::file_size(figure), 2000u);
  }
  EXPECT_NE(report.find("figures/locomotion_mujoco-hopper.png"), std::string::npos);

  // A cell killed part-way leaves its checkpoint (and config.json): here a
  // run of 300 of the 600 steps. --resume continues it to the same tables
  // as the uninterrupted run (wall times aside).
  const std::string resumed_out = dir.file("resumed");
  const fs::path resumed_cell = fs::path(resumed_out) / kCell;
  std::string set;
  for (const char* s : {"hidden_units=16", "batch_size=16", "warmup_steps=100", "eval_every_steps=200", "eval_episodes=2",
                        "max_episode_steps=100"}) {
    set += std::string(" --set ") + s;
  }
  ASSERT_EQ(run_cli("train --agent sac --scene mujoco:hopper --steps 300 --seed 1 --quiet --threads 1 --out " +
                    (resumed_cell / "train").string() + set)
                .exit_code,
            0);
  const SuiteSpec spec = load_suite(suite);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  const auto mujoco_cell = std::find_if(cells.begin(), cells.end(), [](const SuiteCell& c) { return c.dir == kCell; });
  ASSERT_NE(mujoco_cell, cells.end());
  CellConfig written = method_config(*mujoco_cell->method, mujoco_cell->scene);
  written.inputs_digest = inputs_digest(spec, *mujoco_cell);
  write_file_atomically((resumed_cell / "config.json").string(), cell_file_text(written));
  const CliRun resumed = run_cli("suite " + suite + " --out " + resumed_out + " --resume --no-report");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::string("resumed ") + kCell), std::string::npos) << resumed.err;
  const auto resumed_record = nlohmann::json::parse(read_file((resumed_cell / "cell.json").string())).get<CellRecord>();
  EXPECT_TRUE(resumed_record.resumed_training);
  EXPECT_EQ(read_file((resumed_cell / "train" / "evals.csv").string()), read_file((cell / "train" / "evals.csv").string()));
  EXPECT_EQ(without_column((resumed_cell / "train" / "curve.csv").string(), "wall_s"),
            without_column((cell / "train" / "curve.csv").string(), "wall_s"));

  // An edited budget does not keep the cell made with the old one.
  dir.write("suite.yaml", read_file(suite).replace(read_file(suite).find("steps: 600"), 10, "steps: 800"));
  const CliRun edited = run_cli("suite " + suite + " --out " + out + " --resume --no-report");
  EXPECT_EQ(edited.exit_code, 2);
  EXPECT_NE(edited.err.find(std::string(kCell) + ": made with"), std::string::npos) << edited.err;
}

// What a Slurm array task runs (docs/suites.md, "On a cluster"), here
// without Slurm: the same cell code, recorded as having run in a Slurm task.
TEST(SuiteMujocoTest, SuiteCellRunsAMujocoCellAsASlurmTaskWould) {
  TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const CliRun r = run_cli("suite-cell " + suite + " --out " + dir.file("out") + " --cell " + kCell);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::string(kCell) + ": finished"), std::string::npos) << r.out;
  const auto record = nlohmann::json::parse(read_file(dir.file("out/") + kCell + "/cell.json")).get<CellRecord>();
  ASSERT_TRUE(record.ran_on.has_value());
  EXPECT_EQ(record.ran_on->backend, "slurm");
  EXPECT_EQ(record.steps.size(), 1u);
  EXPECT_TRUE(fs::exists(dir.file("out/") + kCell + "/train/evals.csv"));
  // Planners have no cell there to run.
  const CliRun planner = run_cli("suite-cell " + suite + " --out " + dir.file("out") + " --cell cells/nlopt-slsqp/mujoco-hopper/seed-1");
  EXPECT_EQ(planner.exit_code, 2);
  EXPECT_NE(planner.err.find("is not a cell of"), std::string::npos) << planner.err;
}

TEST(SuiteMujocoTest, AMujocoTrainStepGivesStepsInPlaceOfEpisodes) {
  TrainStep train{"td3", "mujoco:ant", 0, 7, false, {"eval_episodes=2"}, {}, 1000000};
  const std::vector<std::string> argv = step_argv("/bin/uavbench", {"train", train, "train/evals.csv"});
  const std::vector<std::string> expected = {"/bin/uavbench", "train", "--agent", "td3", "--scene", "mujoco:ant",
                                             "--steps", "1000000", "--seed", "7", "--out", "train", "--quiet",
                                             "--threads", "1", "--set", "eval_episodes=2"};
  EXPECT_EQ(argv, expected);
  // A resumed one keeps its settings and continues to the same budget.
  train.resume = true;
  const std::vector<std::string> resumed = step_argv("/bin/uavbench", {"train", train, "train/evals.csv"});
  EXPECT_EQ(std::vector<std::string>(resumed.begin() + 6, resumed.begin() + 12),
            (std::vector<std::string>{"--steps", "1000000", "--seed", "7", "--resume", "train"}));
  // A cell from before config.json is read back with its steps.
  CellRecord old;
  old.steps.push_back({"train", argv, 0, 1.0, std::nullopt});
  const std::optional<CellConfig> config = config_from_recorded_steps(old);
  ASSERT_TRUE(config.has_value());
  EXPECT_EQ(config->steps, std::optional<std::uint64_t>(1000000));
  EXPECT_FALSE(config->episodes.has_value());
  // config.json of a UAV cell has no "steps" key: its digest and resume check are as before.
  EXPECT_FALSE(nlohmann::json(CellConfig{"sac", {}, 10, std::nullopt, {}, std::nullopt, std::nullopt, ""}).contains("steps"));
}

}  // namespace
}  // namespace uavbench
