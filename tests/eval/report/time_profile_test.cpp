// Time profiles on hand-made cells: a planner at three budgets, its
// plateau budget (within 1 point of its best rate) and a learner's
// break-even against it.
#include "uavbench/eval/report/time_profile.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/wilson_interval.hpp"
#include "uavbench/eval/report/generalisation_table.hpp"

namespace uavbench::report {
namespace {

constexpr int kQueries = 200;

// `clean` of 200 queries landed clean (the first ones), return -20 each (-50
// when not clean); the first `fast` answers take fast_s, the rest slow_s.
CellResult cell(const std::string& method, const std::string& kind, const std::string& name, double time_limit_s, int clean,
                int fast, double fast_s, double slow_s) {
  CellResult c;
  c.method = method;
  c.kind = kind;
  c.name = name;
  c.scene = "env2-random";
  c.seed = 1;
  c.has_queries = true;
  c.query_time_limit_s = kind == "planner" ? time_limit_s : CellResult::kMissing;
  for (int q = 0; q < kQueries; ++q) {
    c.query_clean.push_back(q < clean);
    c.query_returns.push_back(q < clean ? -20.0 : -50.0);
    c.query_answer_s.push_back(q < fast ? fast_s : slow_s);
    c.query_track_rms.push_back(0.05);
  }
  c.queries_answer_s_total = 0.0;
  for (double t : c.query_answer_s) c.queries_answer_s_total += t;
  if (kind == "learner") c.training_wall_s = 1000.0;
  return c;
}

std::vector<CellResult> cells() {
  return {
      cell("sacher", "learner", "sacher", 0.0, 190, kQueries, 0.001, 0.001),
      // Given out of order: the profile sorts by time limit.
      cell("ompl-sst-5", "planner", "ompl-sst", 5.0, 197, 0, 5.0, 5.0),
      cell("ompl-sst-0.2", "planner", "ompl-sst", 0.2, 150, kQueries, 0.2, 0.2),
      // 97.5%: exactly 1 point below the best (98.5%), so on the plateau.
      cell("ompl-sst-1", "planner", "ompl-sst", 1.0, 195, 150, 0.4, 1.0),
      // One budget only: no profile.
      cell("nlopt-slsqp", "planner", "nlopt-slsqp", 10.0, 180, kQueries, 0.8, 0.8),
  };
}

std::vector<const CellResult*> pointers(const std::vector<CellResult>& v) {
  std::vector<const CellResult*> p;
  for (const CellResult& c : v) p.push_back(&c);
  return p;
}

TEST(TimeProfileTest, APlannerAtSeveralBudgetsIsOneProfileCheapestFirstWithItsPlateau) {
  const std::vector<CellResult> v = cells();
  const std::vector<TimeProfile> profiles = time_profiles(pointers(v));
  ASSERT_EQ(profiles.size(), 1u);
  const TimeProfile& p = profiles[0];
  EXPECT_EQ(p.planner, "ompl-sst");
  ASSERT_EQ(p.budgets.size(), 3u);
  EXPECT_EQ(p.budgets[0].method, "ompl-sst-0.2");
  EXPECT_EQ(p.budgets[1].method, "ompl-sst-1");
  EXPECT_EQ(p.budgets[2].method, "ompl-sst-5");
  EXPECT_EQ(p.plateau, 1u);
  EXPECT_DOUBLE_EQ(p.budgets[1].rate(), 0.975);
  // 150 answers at 0.4 s, 50 at 1 s: median 0.4 s, mean 0.55 s.
  EXPECT_DOUBLE_EQ(p.budgets[1].answer_s_median, 0.4);
  EXPECT_NEAR(p.budgets[1].answer_s_mean, 0.55, 1e-12);
  EXPECT_NEAR(p.budgets[1].mean_return, (195 * -20.0 + 5 * -50.0) / 200.0, 1e-12);
}

TEST(TimeProfileTest, ABudgetMoreThanOnePointBelowTheBestIsNotThePlateau) {
  std::vector<CellResult> v = cells();
  v[3] = cell("ompl-sst-1", "planner", "ompl-sst", 1.0, 194, 150, 0.4, 1.0);  // 97.0%: 1.5 points below
  EXPECT_EQ(time_profiles(pointers(v))[0].plateau, 2u);
}

TEST(TimeProfileTest, TheTablesGiveEveryBudgetWithItsIntervalAndTheBreakEvenAgainstThePlateau) {
  GeneralisationCsv tables;
  const std::string md = generalisation_section(cells(), &tables);
  EXPECT_NE(md.find("ompl-sst-1 (plateau)"), std::string::npos) << md;
  const CsvTable budgets = CsvTable::parse(tables.time_profiles, "time_profiles.csv");
  ASSERT_EQ(budgets.rows(), 3u);
  EXPECT_EQ(budgets.text(1, "method"), "ompl-sst-1");
  EXPECT_EQ(budgets.number(1, "time_limit_s"), 1.0);
  EXPECT_EQ(budgets.number(1, "clean"), 195.0);
  const RateInterval ci = wilson_interval(195, 200);
  EXPECT_DOUBLE_EQ(budgets.number(1, "ci95_low"), ci.low);
  EXPECT_DOUBLE_EQ(budgets.number(1, "ci95_high"), ci.high);
  EXPECT_EQ(budgets.text(0, "plateau"), "false");
  EXPECT_EQ(budgets.text(1, "plateau"), "true");
  EXPECT_EQ(budgets.text(2, "plateau"), "false");
  const CsvTable versus = CsvTable::parse(tables.time_profile_break_even, "time_profile_break_even.csv");
  ASSERT_EQ(versus.rows(), 1u);
  EXPECT_EQ(versus.text(0, "learner"), "sacher");
  EXPECT_EQ(versus.text(0, "plateau_method"), "ompl-sst-1");
  EXPECT_DOUBLE_EQ(versus.number(0, "plateau_answer_s_median"), 0.4);
  // 1000 s of training repaid at 0.55 - 0.001 s a query: 1821.5... -> 1822.
  EXPECT_EQ(versus.number(0, "break_even_queries"), 1822.0);
}

TEST(TimeProfileTest, NoPlannerAtTwoBudgetsNoProfile) {
  std::vector<CellResult> v = cells();
  v.erase(v.begin() + 1, v.begin() + 4);
  GeneralisationCsv tables;
  const std::string md = generalisation_section(v, &tables);
  EXPECT_TRUE(time_profiles(pointers(v)).empty());
  EXPECT_TRUE(tables.time_profiles.empty());
  EXPECT_EQ(md.find("Time profiles"), std::string::npos);
}

}  // namespace
}  // namespace uavbench::report
