// The generalisation table's numbers on hand-made cells whose answers are
// known: gaps, the comparison with the reference planner, break-even.
#include "uavbench/eval/report/generalisation_table.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "uavbench/core/csv_table.hpp"

namespace uavbench::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

CellResult query_cell(const std::string& method, const std::string& kind, std::uint64_t seed, std::vector<double> returns,
                      std::vector<bool> clean, double answer_s, double paid_s) {
  CellResult c;
  c.method = method;
  c.kind = kind;
  c.name = method;
  c.scene = "env1-random";
  c.seed = seed;
  c.has_queries = true;
  c.query_returns = std::move(returns);
  c.query_clean = std::move(clean);
  c.query_answer_s.assign(c.query_returns.size(), answer_s);
  c.query_track_rms.assign(c.query_returns.size(), 0.05);
  if (kind == "learner") {
    c.training_wall_s = paid_s;
  } else {
    c.queries_answer_s_total = paid_s;
  }
  return c;
}

TEST(GeneralisationTableTest, GapsComparisonWithTheReferenceAndBreakEvenComeFromTheAnswers) {
  const std::vector<CellResult> cells = {
      // The reference: the planner with the most clean landings.
      query_cell("nlopt", "planner", 1, {-30.0, -20.0, -40.0}, {true, true, true}, 0.1, 0.3),
      query_cell("rrt", "planner", 1, {-35.0, kNaN, -44.0}, {true, false, true}, 2.0, 6.0),
      query_cell("sacher", "learner", 1, {-30.3, -21.0, -40.4}, {true, true, true}, 0.002, 98.0),
      query_cell("sacher", "learner", 2, {-31.5, -20.0, -60.0}, {true, true, false}, 0.002, 102.0),
  };
  GeneralisationCsv tables;
  const std::string md = generalisation_section(cells, &tables);
  const std::string& csv = tables.methods;
  const std::string& seeds_csv = tables.seeds;
  EXPECT_NE(md.find("reference planner: nlopt"), std::string::npos) << md;
  const CsvTable table = CsvTable::parse(csv, "generalisation.csv");
  ASSERT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.text(0, "method"), "nlopt");
  EXPECT_EQ(table.text(2, "method"), "sacher");
  // Clean: nlopt 3/3, rrt 2/3, sacher 5/6 with a worst seed of 2/3.
  EXPECT_DOUBLE_EQ(table.number(1, "clean_rate"), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(table.number(2, "clean_rate"), 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(table.number(2, "clean_rate_worst_seed"), 2.0 / 3.0);
  // The best answers are -30, -20, -40 (all nlopt's, sacher seed 2 ties on
  // query 1): sacher's gaps 0.3, 1, 0.4, 1.5, 0, 20 -> mean 23.2 / 6.
  EXPECT_NEAR(table.number(2, "mean_gap_to_best"), 23.2 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(table.number(0, "mean_gap_to_best"), 0.0);
  // rrt answered queries 0 and 2 only: its gaps 5 and 4.
  EXPECT_DOUBLE_EQ(table.number(1, "mean_gap_to_best"), 4.5);
  // vs reference, (R - R_ref) / |R_ref| per seed with R_ref = -30 (nlopt's
  // mean), then the mean over the seeds.
  const double seed1 = (-91.7 / 3.0 + 30.0) / 30.0, seed2 = (-111.5 / 3.0 + 30.0) / 30.0;
  EXPECT_NEAR(table.number(2, "return_vs_reference"), 0.5 * (seed1 + seed2), 1e-12);
  // rrt against nlopt on the queries both answered (0 and 2): -39.5 vs -35.
  EXPECT_NEAR(table.number(1, "return_vs_reference"), (-39.5 + 35.0) / 35.0, 1e-12);
  // Break-even: 100 s of training over (0.1 - 0.002) s saved per query.
  EXPECT_DOUBLE_EQ(table.number(2, "break_even_queries"), std::ceil(100.0 / 0.098));
  EXPECT_DOUBLE_EQ(table.number(2, "paid_s"), 100.0);
  EXPECT_DOUBLE_EQ(table.number(0, "paid_s"), 0.3);
  EXPECT_EQ(table.text(0, "break_even_queries"), "");  // planners repay nothing
  const CsvTable seeds = CsvTable::parse(seeds_csv, "generalisation_seeds.csv");
  ASSERT_EQ(seeds.rows(), 2u);
  EXPECT_DOUBLE_EQ(seeds.number(1, "clean"), 2.0);
  EXPECT_NEAR(seeds.number(0, "return_vs_reference"), seed1, 1e-12);
  // Against each planner: nlopt as the reference above; rrt on the queries
  // both answered (0 and 2), its mean answer time 2 s.
  const CsvTable versus = CsvTable::parse(tables.versus_planners, "generalisation_vs_planners.csv");
  ASSERT_EQ(versus.rows(), 4u);
  EXPECT_EQ(versus.text(0, "planner"), "nlopt");
  EXPECT_NEAR(versus.number(0, "return_vs_planner"), seed1, 1e-12);
  EXPECT_EQ(versus.text(2, "planner"), "rrt");
  EXPECT_EQ(versus.text(2, "seed"), "1");
  EXPECT_NEAR(versus.number(2, "return_vs_planner"), ((-30.3 - 40.4) / 2.0 + 39.5) / 39.5, 1e-12);
  EXPECT_DOUBLE_EQ(versus.number(2, "break_even_queries"), std::ceil(98.0 / (2.0 - 0.002)));
  // Where both land clean: seed 2 against nlopt leaves out query 2, its
  // collision (-60 against -40), so only queries 0 and 1 count.
  EXPECT_EQ(versus.number(1, "both_clean"), 2.0);
  EXPECT_NEAR(versus.number(1, "return_vs_planner_both_clean"), ((-31.5 - 20.0) / 2.0 + 25.0) / 25.0, 1e-12);
  EXPECT_EQ(versus.number(0, "both_clean"), 3.0);
  EXPECT_NEAR(versus.number(0, "return_vs_planner_both_clean"), seed1, 1e-12);
  EXPECT_DOUBLE_EQ(versus.number(3, "break_even_queries"), std::ceil(102.0 / (2.0 - 0.002)));
  EXPECT_NE(md.find("| sacher | rrt |"), std::string::npos) << md;
}

TEST(GeneralisationTableTest, APolicySlowerThanThePlannerNeverBreaksEven) {
  const std::vector<CellResult> cells = {
      query_cell("nlopt", "planner", 1, {-30.0}, {true}, 0.001, 0.001),
      query_cell("sac", "learner", 1, {-30.0}, {true}, 0.002, 50.0),
  };
  GeneralisationCsv tables;
  generalisation_section(cells, &tables);
  EXPECT_EQ(CsvTable::parse(tables.methods, "g.csv").text(1, "break_even_queries"), "never");
  EXPECT_EQ(CsvTable::parse(tables.versus_planners, "v.csv").text(0, "break_even_queries"), "never");
}

TEST(GeneralisationTableTest, RatesHaveWilsonIntervalsSeedsAsTheUnitAndAnEasyHardSplit) {
  // Queries 0 and 1 easy, 2 and 3 hard. Seed 1 lands the easy ones, seed 2
  // one of each: all 4/8 (seeds 50%, 50%), easy 3/4 (100%, 50%), hard 1/4 (0%, 50%).
  CellResult seed1 = query_cell("sacher", "learner", 1, {-20, -20, -60, -60}, {true, true, false, false}, 0.001, 10.0);
  CellResult seed2 = query_cell("sacher", "learner", 2, {-20, -60, -20, -60}, {true, false, true, false}, 0.001, 10.0);
  CellResult planner = query_cell("nlopt", "planner", 1, {-20, -20, -20, -20}, {true, true, true, true}, 0.1, 0.4);
  for (CellResult* c : {&seed1, &seed2, &planner}) c->query_easy = {true, true, false, false};
  GeneralisationCsv tables;
  const std::string md = generalisation_section({planner, seed1, seed2}, &tables);
  const CsvTable table = CsvTable::parse(tables.methods, "generalisation.csv");
  ASSERT_EQ(table.text(1, "method"), "sacher");
  EXPECT_EQ(table.number(1, "all_queries"), 8);
  EXPECT_NEAR(table.number(1, "all_ci95_low"), 0.215216, 1e-6);  // Wilson, 4 of 8
  EXPECT_NEAR(table.number(1, "all_ci95_high"), 0.784784, 1e-6);
  EXPECT_DOUBLE_EQ(table.number(1, "all_seed_mean"), 0.5);
  EXPECT_DOUBLE_EQ(table.number(1, "all_seed_std"), 0.0);
  EXPECT_EQ(table.number(1, "easy_clean"), 3);
  EXPECT_DOUBLE_EQ(table.number(1, "easy_clean_rate"), 0.75);
  EXPECT_NEAR(table.number(1, "easy_ci95_low"), 0.300642, 1e-6);
  EXPECT_NEAR(table.number(1, "easy_seed_std"), std::sqrt(0.125), 1e-12);
  EXPECT_EQ(table.text(1, "hard_seeds"), "0;0.5");
  EXPECT_NEAR(table.number(1, "hard_ci95_high"), 0.699358, 1e-6);
  // One planner seed: no std.
  EXPECT_EQ(table.text(0, "all_seed_std"), "");
  EXPECT_DOUBLE_EQ(table.number(0, "hard_clean_rate"), 1.0);
  const CsvTable seeds = CsvTable::parse(tables.seeds, "generalisation_seeds.csv");
  EXPECT_DOUBLE_EQ(seeds.number(0, "easy_clean_rate"), 1.0);
  EXPECT_DOUBLE_EQ(seeds.number(1, "hard_clean_rate"), 0.5);
  EXPECT_NE(md.find("2 of the 4 queries are easy"), std::string::npos) << md;
  EXPECT_NE(md.find("| 50.0% (4/8) [21.5, 78.5] | 50.0 ± 0.0% (50.0, 50.0) | 75.0% (3/4) [30.1, 95.4] | 75.0 ± 35.4% (100.0, 50.0) |"),
            std::string::npos)
      << md;
}

TEST(GeneralisationTableTest, CellsWithoutQueriesGiveNoSection) {
  CellResult plain;
  plain.method = "sacher";
  plain.kind = "learner";
  GeneralisationCsv tables{"x", "y", "z", "u", "v"};
  EXPECT_EQ(generalisation_section({plain}, &tables), "");
  EXPECT_TRUE(tables.methods.empty());
  EXPECT_TRUE(tables.seeds.empty());
  EXPECT_TRUE(tables.versus_planners.empty());
  EXPECT_TRUE(tables.time_profiles.empty());
  EXPECT_TRUE(tables.time_profile_break_even.empty());
}

}  // namespace
}  // namespace uavbench::report
