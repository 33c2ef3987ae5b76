// The MuJoCo section's tables on hand-made cells whose numbers are known:
// means and ranges over seeds, the share of the SB3 zoo's number, the
// velocity error, the learning time beside the paper's Table III.
#include "uavbench/eval/report/locomotion_table.hpp"

#include <gtest/gtest.h>

#include "locomotion_cell.hpp"
#include "support/mujoco.hpp"
#include "uavbench/core/csv_table.hpp"

namespace uavbench::report {
namespace {

constexpr double kZooSacHopper = 2325.547;  // rl-baselines3-zoo, benchmark.md, sac Hopper-v3
constexpr double kZooTd3Hopper = 3606.390;

CellResult mujoco_cell(const std::string& agent, const std::string& scene, std::uint64_t seed, double final_return,
                       double best_return, const std::string& host = "here") {
  CellResult c = locomotion_cell(agent, scene, seed);
  c.host = host;
  LocomotionCellResult& l = *c.locomotion;
  l.steps_done = 1000000;
  l.target_steps = 1000000;
  l.final_return = final_return;
  l.best_return = best_return;
  l.wall_s = 7200.0;  // 2 h: 138.9 steps/s
  l.env_s = 720.0;
  l.updates = 990000;
  l.update_ms = 6.5;
  return c;
}

const ReportMachine kMachine{"here", "Test CPU @ 2 GHz"};

TEST(LocomotionTableTest, SharesOfTheZooAreOfTheSameAlgorithmOrOfSac) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();  // reading a MuJoCo cell names its task
  std::vector<CellResult> cells = {
      mujoco_cell("sac", "mujoco:hopper", 1, 1000.0, 1500.0), mujoco_cell("sac", "mujoco:hopper", 2, 2000.0, 2100.0),
      mujoco_cell("td3", "mujoco:hopper", 1, kZooTd3Hopper, kZooTd3Hopper),
      mujoco_cell("ddpg", "mujoco:hopper", 1, kZooSacHopper / 2, 1300.0, "node7"),
      CellResult{},  // a UAV cell: not in this section
  };
  cells.back().scene = "env1";
  std::string csv, time_csv;
  const std::string md = locomotion_section(cells, kMachine, &csv, &time_csv);
  const CsvTable table = CsvTable::parse(csv, "locomotion.csv");
  ASSERT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.text(0, "method"), "sac");
  EXPECT_DOUBLE_EQ(table.number(0, "final_return_mean"), 1500.0);
  EXPECT_DOUBLE_EQ(table.number(0, "final_return_min"), 1000.0);
  EXPECT_DOUBLE_EQ(table.number(0, "final_return_max"), 2000.0);
  EXPECT_DOUBLE_EQ(table.number(0, "best_return_mean"), 1800.0);
  EXPECT_DOUBLE_EQ(table.number(0, "percent_of_zoo"), 100.0 * 1500.0 / kZooSacHopper);
  EXPECT_EQ(table.text(0, "percent_of"), "sac");
  EXPECT_DOUBLE_EQ(table.number(1, "percent_of_zoo"), 100.0);  // TD3 against the zoo's TD3
  EXPECT_EQ(table.text(1, "percent_of"), "td3");
  EXPECT_DOUBLE_EQ(table.number(2, "percent_of_zoo"), 50.0);  // DDPG against the zoo's SAC
  EXPECT_EQ(table.text(2, "percent_of"), "sac");
  // 65 % = 1500 / 2325.5; the range only where there are seeds to span.
  EXPECT_NE(md.find("| mujoco:hopper | sac | 2 | 1000000 | 1500.0 [1000.0, 2000.0] | – | 1800.0 [1500.0, 2100.0] | 2326 | 3606 | 65 % |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| mujoco:hopper | td3 | 1 | 1000000 | 3606.4 | – | 3606.4 | 2326 | 3606 | 100 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 50 % of SAC |"), std::string::npos) << md;
  EXPECT_EQ(md.find("not at equal budgets"), std::string::npos) << "every run took the zoo's 1 M steps";

  // Learning time: 2 h a run, 1e6 / 7200 = 139 steps/s, 10 % in MuJoCo, the paper's 5.08 h for SAC.
  const CsvTable time = CsvTable::parse(time_csv, "locomotion_time.csv");
  ASSERT_EQ(time.rows(), 3u);
  EXPECT_DOUBLE_EQ(time.number(0, "hours_mean"), 2.0);
  EXPECT_DOUBLE_EQ(time.number(0, "env_steps_per_s_mean"), 1e6 / 7200.0);
  EXPECT_DOUBLE_EQ(time.number(0, "mujoco_share_mean"), 0.1);
  EXPECT_DOUBLE_EQ(time.number(0, "paper_hours"), 5.08);
  EXPECT_EQ(time.text(1, "paper_hours"), "");  // the paper has no TD3
  EXPECT_DOUBLE_EQ(time.number(2, "paper_hours"), 6.12);
  EXPECT_EQ(time.text(0, "machine"), "this machine");
  EXPECT_EQ(time.text(2, "machine"), "node7");  // ran elsewhere
  EXPECT_NE(md.find("| mujoco:hopper | sac | 2 | 1000000 | 2.000 [2.000, 2.000] | 139 ± 0 | 6.50 ± 0.00 | 10 | this machine | 5.08 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("here: Test CPU @ 2 GHz (from /proc/cpuinfo)"), std::string::npos) << md;
}

TEST(LocomotionTableTest, VelocityGoalsGetTheirErrorAndNoZooAnchor) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();  // reading a MuJoCo cell names its task
  std::vector<CellResult> cells = {mujoco_cell("sacher", "mujoco:ant-velocity", 1, -300.0, -250.0),
                                   mujoco_cell("sacher", "mujoco:ant-velocity", 2, -500.0, -450.0)};
  cells[0].locomotion->final_velocity_error = 0.2;
  cells[1].locomotion->final_velocity_error = 0.4;
  cells[1].locomotion->steps_done = 600000;  // one seed stopped early
  // Final evaluations whose episodes last 800 and 600 steps on average.
  for (const auto& [cell, steps] : {std::pair{0, 800.0}, {1, 600.0}}) {
    cells[cell].locomotion->evaluations.push_back({100000, -1.0, 1000.0});
    cells[cell].locomotion->evaluations.push_back({200000, -1.0, steps});
  }
  std::string csv, time_csv;
  const std::string md = locomotion_section(cells, kMachine, &csv, &time_csv);
  const CsvTable table = CsvTable::parse(csv, "locomotion.csv");
  ASSERT_EQ(table.rows(), 1u);
  EXPECT_EQ(table.text(0, "task"), "ant");
  EXPECT_DOUBLE_EQ(table.number(0, "velocity_error_mean"), 0.3);
  EXPECT_DOUBLE_EQ(table.number(0, "final_episode_steps_mean"), 700.0);
  EXPECT_EQ(table.text(0, "zoo_sac_1m"), "");
  EXPECT_EQ(table.text(0, "percent_of_zoo"), "");
  EXPECT_EQ(md.find("### Returns beside"), std::string::npos) << "no standard task: no zoo table";
  EXPECT_NE(md.find("| mujoco:ant-velocity | sacher | 2 | 600000–1000000 | 0.300 [0.200, 0.400] | 700 [600, 800] | "
                    "-400.0 [-500.0, -300.0] |"),
            std::string::npos)
      << md;
  EXPECT_DOUBLE_EQ(CsvTable::parse(time_csv, "t").number(0, "paper_hours"), 6.11);  // the paper's SACHER on Ant-v2
}

// A run ends with the episode its last step falls in: its final evaluation,
// not its steps run, says whether the share of the zoo is at equal budgets.
TEST(LocomotionTableTest, EqualBudgetsAreJudgedByTheFinalEvaluationsStep) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();  // reading a MuJoCo cell names its task
  std::vector<CellResult> cells = {mujoco_cell("sac", "mujoco:hopper", 1, 3000.0, 3000.0)};
  cells[0].locomotion->steps_done = 1000076;  // the episode of step 1,000,000 ended 76 steps later
  cells[0].locomotion->evaluations = {{990000, 2900.0}, {1000000, 3000.0}};
  std::string csv, time_csv;
  std::string md = locomotion_section(cells, kMachine, &csv, &time_csv);
  EXPECT_NE(md.find("| mujoco:hopper | sac | 1 | 1000076 | 3000.0 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("not at equal budgets"), std::string::npos) << md;
  EXPECT_NE(md.find("Every final evaluation is at the zoo's 1 M steps"), std::string::npos) << md;

  cells[0].locomotion->evaluations.pop_back();  // stopped before its evaluation at 1 M
  md = locomotion_section(cells, kMachine, &csv, &time_csv);
  EXPECT_NE(md.find("not at equal budgets"), std::string::npos) << md;
}

// A low final return of a task that terminates is often falls: the table
// shows the final evaluation's mean episode length beside it.
TEST(LocomotionTableTest, TheFinalEpisodeLengthIsTheLastEvaluations) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();  // reading a MuJoCo cell names its task
  std::vector<CellResult> cells = {mujoco_cell("sac", "mujoco:ant", 1, 3229.2, 3963.9),
                                   mujoco_cell("sac", "mujoco:ant", 2, 4000.0, 4000.0)};
  cells[0].locomotion->evaluations = {{990000, 3100.0, 1000.0}, {1000000, 3229.2, 842.8}};
  cells[1].locomotion->evaluations = {{1000000, 4000.0, 1000.0}};
  std::string csv, time_csv;
  const std::string md = locomotion_section(cells, kMachine, &csv, &time_csv);
  EXPECT_NE(md.find("| 3614.6 [3229.2, 4000.0] | 921 [843, 1000] | "), std::string::npos) << md;
  EXPECT_NE(md.find("Final episode length"), std::string::npos) << md;
  EXPECT_DOUBLE_EQ(CsvTable::parse(csv, "l").number(0, "final_episode_steps_mean"), (842.8 + 1000.0) / 2.0);
}

TEST(LocomotionTableTest, NoMujocoCellsNoSection) {
  std::vector<CellResult> cells(1);
  cells[0].scene = "env1";
  std::string csv = "x", time_csv = "y";
  EXPECT_EQ(locomotion_section(cells, kMachine, &csv, &time_csv), "");
  EXPECT_EQ(csv, "");
  EXPECT_EQ(time_csv, "");
}

}  // namespace
}  // namespace uavbench::report
