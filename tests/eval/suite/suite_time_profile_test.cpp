// A suite that gives one planner two time limits: the report's time
// profile, its table, the break-even against the plateau and the figure.
#include <filesystem>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;

TEST(SuiteTimeProfileTest, APlannerAtTwoTimeLimitsGetsItsProfileTableAndFigure) {
  testing::TempDir dir;
  ASSERT_EQ(testing::run_cli("queries --scene env1-random --count 3 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  write_file_atomically(dir.file("suite.yaml"),
                        "name: time-profile-smoke\n"
                        "scenes: [env1-random]\n"
                        "seeds: [1]\n"
                        "learners:\n"
                        "  - {agent: sacher, episodes: 2, set: {warmup_steps: 100}}\n"
                        "planners:\n"
                        "  - {planner: nlopt-slsqp, label: nlopt-slsqp-2, time_limit: 2}\n"
                        "  - {planner: nlopt-slsqp, label: nlopt-slsqp-0.3, time_limit: 0.3}\n"
                        "queries: {env1-random: q.csv}\n");
  const testing::CliRun r = testing::run_cli("suite " + dir.file("suite.yaml") + " --out " + dir.file("out") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable budgets = CsvTable::read(dir.file("out/tables/time_profiles.csv"));
  ASSERT_EQ(budgets.rows(), 2u);
  EXPECT_EQ(budgets.text(0, "method"), "nlopt-slsqp-0.3");  // cheapest first, whatever the suite's order
  EXPECT_EQ(budgets.number(0, "time_limit_s"), 0.3);
  EXPECT_EQ(budgets.number(1, "time_limit_s"), 2.0);
  EXPECT_EQ(budgets.number(0, "queries"), 3.0);
  // Exactly one plateau budget, and the break-even names it.
  const int plateau = budgets.text(0, "plateau") == "true" ? 0 : 1;
  EXPECT_EQ(budgets.text(1 - plateau, "plateau"), "false");
  const CsvTable versus = CsvTable::read(dir.file("out/tables/time_profile_break_even.csv"));
  ASSERT_EQ(versus.rows(), 1u);
  EXPECT_EQ(versus.text(0, "learner"), "sacher");
  EXPECT_EQ(versus.text(0, "plateau_method"), budgets.text(plateau, "method"));
  EXPECT_EQ(versus.number(0, "plateau_answer_s_median"), budgets.number(plateau, "answer_s_median"));
  EXPECT_TRUE(fs::exists(dir.file("out/figures/time_profile_env1-random.png")));
  EXPECT_NE(read_file(dir.file("out/report.md")).find("figures/time_profile_env1-random.png"), std::string::npos);
}

}  // namespace
}  // namespace uavbench
