// The aggregates of queries.csv: the easy/hard split, the fallback's block
// and the file's fallback columns, on outcomes made by hand.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "uavbench/eval/queries/query_scoring.hpp"

namespace uavbench::eval {
namespace {

QueryOutcome outcome(int id, bool clean, const std::string& source, double answer_s, double fallback_s) {
  QueryOutcome o;
  o.query = id;
  o.status = "flown";
  o.answered = true;
  o.landed = clean;
  o.clean = clean;
  o.total_return = -10.0 * id;
  o.answer_s = answer_s;
  o.source = source;
  o.policy_s = source.empty() ? kNotMeasured : 0.001;
  o.fallback_s = fallback_s;
  return o;
}

TEST(QuerySummary, EasyAndHardAreCountedApart) {
  const std::vector<QueryOutcome> outcomes = {outcome(0, true, "", 0.1, kNotMeasured), outcome(1, false, "", 0.1, kNotMeasured),
                                              outcome(2, true, "", 0.1, kNotMeasured), outcome(3, true, "", 0.1, kNotMeasured)};
  const std::vector<bool> easy = {true, true, false, false};
  const QueriesSummary s = summarise_queries(outcomes, &easy);
  ASSERT_TRUE(s.easy && s.hard);
  EXPECT_EQ(s.easy->queries, 2);
  EXPECT_EQ(s.easy->clean, 1);
  EXPECT_EQ(s.hard->queries, 2);
  EXPECT_EQ(s.hard->clean, 2);
  EXPECT_FALSE(s.fallback);
  const nlohmann::json j = s;
  EXPECT_DOUBLE_EQ(j["easy"]["clean_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["hard"]["clean_rate_ci95"][1].get<double>(), 1.0);
  EXPECT_NEAR(j["clean_rate_ci95"][0].get<double>(), 0.300642, 1e-6);  // 3 of 4
  EXPECT_FALSE(summarise_queries(outcomes).easy);
}

TEST(QuerySummary, TheFallbackBlockCountsWhoAnsweredAndThePlannersTime) {
  const std::vector<QueryOutcome> outcomes = {
      outcome(0, true, kPolicySource, 0.002, kNotMeasured),  // the flight was clean
      outcome(1, true, "ompl-sst", 1.5, 1.25),               // the planner answered clean
      outcome(2, false, kPolicySource, 2.5, 2.0),            // asked, but nothing clean came back
      outcome(3, true, "nlopt-slsqp", 0.75, 0.5)};
  const QueriesSummary s = summarise_queries(outcomes);
  ASSERT_TRUE(s.fallback);
  EXPECT_EQ(s.clean, 3);
  EXPECT_EQ(s.fallback->policy_clean, 1);
  EXPECT_EQ(s.fallback->asked, 3);
  EXPECT_EQ(s.fallback->planner_clean, 2);
  EXPECT_DOUBLE_EQ(s.fallback->planner_s_total, 3.75);
  EXPECT_DOUBLE_EQ(s.fallback->planner_s_median, 1.25);
  EXPECT_DOUBLE_EQ(s.answer_s_total, 4.752);
  const QueriesSummary back = nlohmann::json(s).get<QueriesSummary>();
  ASSERT_TRUE(back.fallback);
  EXPECT_EQ(back.fallback->planner_clean, 2);
  EXPECT_DOUBLE_EQ(back.fallback->planner_s_total, 3.75);
}

TEST(QuerySummary, FallbackColumnsRoundTripAndArePresentOnlyWithAFallback) {
  const std::vector<QueryOutcome> plain = {outcome(0, true, "", 0.1, kNotMeasured)};
  EXPECT_EQ(query_outcomes_csv(plain).find("source"), std::string::npos);
  const std::vector<QueryOutcome> outcomes = {outcome(0, true, kPolicySource, 0.002, kNotMeasured),
                                              outcome(1, true, "ompl-sst", 1.5, 1.25)};
  const std::string text = query_outcomes_csv(outcomes);
  EXPECT_NE(text.find(",source,policy_s,fallback_s\n"), std::string::npos) << text;
  const testing::TempDir dir;
  const std::string file = dir.write("queries.csv", text);
  const std::vector<QueryOutcome> back = read_query_outcomes_csv(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].source, "policy");
  EXPECT_TRUE(std::isnan(back[0].fallback_s));
  EXPECT_EQ(back[1].source, "ompl-sst");
  EXPECT_DOUBLE_EQ(back[1].fallback_s, 1.25);
  EXPECT_DOUBLE_EQ(back[1].policy_s, 0.001);
}

}  // namespace
}  // namespace uavbench::eval
