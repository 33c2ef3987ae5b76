// The MuJoCo section's figures on hand-made cells: what each line is drawn
// from (the data files beside the figures), and which figures a standard
// task and a velocity-goal variant get.
#include "uavbench/eval/report/locomotion_figures.hpp"

#include <gtest/gtest.h>

#include "uavbench/core/io.hpp"
#include "locomotion_cell.hpp"
#include "support/mujoco.hpp"
#include "support/temp_dir.hpp"

namespace uavbench::report {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// A cell with evaluations at 10 k, 20 k (and 30 k if `longer`): returns
// base, base + 10 (, base + 20); velocity errors error0, error0 / 2 (, ...).
CellResult cell(const std::string& agent, const std::string& scene, std::uint64_t seed, double base, double error0,
                bool longer = false) {
  CellResult c = locomotion_cell(agent, scene, seed);
  LocomotionCellResult& l = *c.locomotion;
  for (int i = 0; i < (longer ? 3 : 2); ++i) {
    LocomotionCellResult::Evaluation e;
    e.env_steps = 10000u * static_cast<std::uint64_t>(i + 1);
    e.mean_return = base + 10.0 * i;
    e.mean_steps = 1000.0;
    if (l.velocity_goal) e.velocity_error = error0 / (1 << i);
    l.evaluations.push_back(e);
  }
  // Training episodes ending at 5 k, 9.5 k, 18.5 k and 20 k steps: the last
  // two are in the run's last tenth (after 18 k).
  if (l.velocity_goal) {
    for (const auto& [steps, terminated] : {std::pair{5000, false}, {9500, false}, {18500, true}, {20000, false}}) {
      l.goal_episodes.push_back({static_cast<std::uint64_t>(steps), base / 1000.0, base / 2000.0, terminated});
    }
  }
  return c;
}

TEST(LocomotionFiguresTest, AVelocityGoalGetsItsErrorFigureAndAStandardTaskItsReturnsOnly) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();  // reading a MuJoCo cell names its task
  TempDir dir;
  const fs::path out = dir.file("report");
  std::vector<CellResult> cells = {cell("sac", "mujoco:hopper", 1, 100.0, 0.0),
                                   cell("sac", "mujoco:hopper-velocity", 1, 100.0, 0.75),
                                   cell("sac", "mujoco:hopper-velocity", 2, 300.0, 0.25, true),
                                   cell("sacher", "mujoco:hopper-velocity", 1, 500.0, 0.5)};
  cells[2].method_index = 0;
  cells[3].method_index = 1;
  const std::string md = locomotion_figures_section(out, cells);
  for (const char* figure : {"locomotion_mujoco-hopper", "locomotion_mujoco-hopper-velocity",
                             "locomotion_mujoco-hopper-velocity_velocity_error"}) {
    EXPECT_NE(md.find(std::string("figures/") + figure + ".png"), std::string::npos) << figure << "\n" << md;
    for (const char* extension : {".png", ".svg"}) {
      const fs::path file = out / "figures" / (std::string(figure) + extension);
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 2000u) << file;
    }
  }
  EXPECT_FALSE(fs::exists(out / "figures" / "locomotion_mujoco-hopper_velocity_error.png")) << "no goal, no error";

  // Two SAC seeds: mean, min and max where both were evaluated; the longer
  // seed's last evaluation alone.
  const std::string data = "locomotion_mujoco-hopper-velocity";
  EXPECT_EQ(read_file((out / "figures" / "data" / (data + "_sac.dat")).string()),
            "# env_steps mean min max seeds (mean return)\n"
            "10000 200 100 300 2\n"
            "20000 210 110 310 2\n"
            "30000 320 320 320 1\n");
  EXPECT_EQ(read_file((out / "figures" / "data" / (data + "_velocity_error_sac.dat")).string()),
            "# env_steps mean min max seeds (mean |v − v*|)\n"
            "10000 0.5 0.25 0.75 2\n"
            "20000 0.25 0.125 0.375 2\n"
            "30000 0.0625 0.0625 0.0625 1\n");
  EXPECT_EQ(read_file((out / "figures" / "data" / (data + "_velocity_error_sacher.dat")).string()),
            "# env_steps mean min max seeds (mean |v − v*|)\n"
            "10000 0.5 0.5 0.5 1\n"
            "20000 0.25 0.25 0.25 1\n");
  // Tracking: each seed's episodes of its last tenth of steps (seed 1's
  // window starts after 18 k, seed 2's too: its episodes end at 20 k).
  EXPECT_EQ(read_file((out / "figures" / "data" / (data + "_tracking_sac.dat")).string()),
            "# goal mean_velocity terminated env_steps seed (training episodes of the last 10 % of each run's steps)\n"
            "0.1 0.05 1 18500 1\n"
            "0.1 0.05 0 20000 1\n"
            "0.3 0.15 1 18500 2\n"
            "0.3 0.15 0 20000 2\n");
  for (const char* extension : {".png", ".svg"}) {
    EXPECT_TRUE(fs::exists(out / "figures" / (data + "_tracking" + extension)));
  }
  EXPECT_NE(md.find("figures/" + data + "_tracking.png"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(out / "figures" / "locomotion_mujoco-hopper_tracking.png")) << "no goal, no tracking";

  // The zoo's lines are returns of the standard task: on neither figure of the variant.
  EXPECT_NE(read_file((out / "figures" / "data" / "locomotion_mujoco-hopper.png.gp").string()).find("SB3 zoo SAC"),
            std::string::npos);
  EXPECT_EQ(read_file((out / "figures" / "data" / (data + ".png.gp")).string()).find("SB3 zoo"), std::string::npos);
  EXPECT_EQ(read_file((out / "figures" / "data" / (data + "_velocity_error.png.gp")).string()).find("SB3 zoo"),
            std::string::npos);

  // The error falls over decades, so its axis is logarithmic; a return can be negative, so its axis is not.
  EXPECT_NE(read_file((out / "figures" / "data" / (data + "_velocity_error.png.gp")).string()).find("set logscale y"),
            std::string::npos);
  EXPECT_EQ(read_file((out / "figures" / "data" / (data + ".png.gp")).string()).find("logscale"), std::string::npos);
}

TEST(LocomotionFiguresTest, NoMujocoCellsNoSection) {
  TempDir dir;
  CellResult uav;
  uav.scene = "env1";
  EXPECT_EQ(locomotion_figures_section(dir.file("report"), {uav}), "");
}

}  // namespace
}  // namespace uavbench::report
