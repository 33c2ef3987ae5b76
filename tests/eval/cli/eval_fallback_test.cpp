// `eval --policy DIR --queries FILE --fallback TEACHER`: a policy that has
// barely trained fails most queries of env2-random, and the planner answers
// those; every number of queries.csv and queries.json is checked against a
// run of the same policy without the fallback.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/demonstration_teacher.hpp"

namespace uavbench {
namespace {

using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

constexpr int kQueries = 4;

class EvalFallbackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(run_cli("train --agent sacher --scene env2-random --episodes 3 --seed 2 --quiet --set warmup_steps=100 --out " +
                      dir.file("train"))
                  .exit_code,
              0);
    ASSERT_EQ(run_cli("queries --scene env2-random --count " + std::to_string(kQueries) + " --seed 1 --out " + dir.file("q.csv"))
                  .exit_code,
              0);
  }
  std::string eval(const std::string& flags, const std::string& out) {
    return "eval --policy " + dir.file("train") + " --queries " + dir.file("q.csv") + " --out " + dir.file(out) + flags;
  }
  TempDir dir;
};

TEST_F(EvalFallbackTest, ThePlannerAnswersWhereTheFlightIsNotCleanAndEveryTimeIsCounted) {
  const CliRun alone = run_cli(eval("", "alone"));
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  const CliRun fallback = run_cli(eval(" --fallback ompl-sst:0.5", "fallback"));
  ASSERT_EQ(fallback.exit_code, 0) << fallback.err;
  EXPECT_NE(fallback.err.find("fallback ompl-sst:0.5"), std::string::npos) << fallback.err;

  const CsvTable own = CsvTable::read(dir.file("alone/queries.csv"));
  const CsvTable rows = CsvTable::read(dir.file("fallback/queries.csv"));
  EXPECT_FALSE(own.has_column("source"));  // without a fallback the file is as before
  ASSERT_EQ(rows.rows(), static_cast<std::size_t>(kQueries));
  int policy_clean = 0, planner_clean = 0, asked = 0;
  double planner_s = 0.0, answer_s = 0.0;
  for (std::size_t q = 0; q < rows.rows(); ++q) {
    const bool flight_clean = own.text(q, "clean") == "1";
    const std::string source = rows.text(q, "source");
    const double policy_s = rows.number(q, "policy_s");
    EXPECT_GT(policy_s, 0.0);
    EXPECT_GE(rows.number(q, "answer_s"), policy_s) << "query " << q;
    answer_s += rows.number(q, "answer_s");
    if (flight_clean) {
      // A clean flight is the answer: the planner is not asked.
      ++policy_clean;
      EXPECT_EQ(source, "policy");
      EXPECT_EQ(rows.text(q, "fallback_s"), "");
      EXPECT_EQ(rows.number(q, "return"), own.number(q, "return"));
      continue;
    }
    ++asked;
    const double fallback_s = rows.number(q, "fallback_s");
    planner_s += fallback_s;
    EXPECT_GT(fallback_s, 0.1) << "query " << q;
    // The failed flight, its replay and the planning are all in the answer's time.
    EXPECT_GE(rows.number(q, "answer_s"), policy_s + fallback_s) << "query " << q;
    if (source == "ompl-sst") {
      ++planner_clean;
      EXPECT_EQ(rows.text(q, "clean"), "1") << "query " << q;
      EXPECT_EQ(rows.text(q, "status"), "exact");  // the planner's, where a flight says "flown"
    } else {
      // No clean answer from the planner: the flight stays, never worse.
      EXPECT_EQ(source, "policy");
      EXPECT_EQ(rows.number(q, "return"), own.number(q, "return"));
    }
  }
  EXPECT_GE(asked, 2);          // a policy of three episodes lands few of these
  EXPECT_GE(planner_clean, 2);  // SST lands 98.5% of env2-random's queries

  const auto summary = nlohmann::json::parse(read_file(dir.file("fallback/queries.json")));
  EXPECT_EQ(nlohmann::json::parse(fallback.out), summary);
  const auto& f = summary["fallback"];
  EXPECT_EQ(f["teacher"], "ompl-sst:0.5");
  EXPECT_EQ(f["policy_clean"].get<int>(), policy_clean);
  EXPECT_EQ(f["policy_clean"].get<int>(), nlohmann::json::parse(alone.out)["clean"].get<int>());
  EXPECT_EQ(f["asked"].get<int>(), asked);
  EXPECT_EQ(f["planner_clean"].get<int>(), planner_clean);
  EXPECT_EQ(summary["clean"].get<int>(), policy_clean + planner_clean);
  EXPECT_NEAR(f["planner_s_total"].get<double>(), planner_s, 1e-9);
  EXPECT_NEAR(summary["answer_s_total"].get<double>(), answer_s, 1e-9);
  EXPECT_FALSE(nlohmann::json::parse(alone.out).contains("fallback"));
}

TEST_F(EvalFallbackTest, ABadTeacherIsOneLineNamingTheFlagAndWritesNothing) {
  const CliRun r = run_cli(eval(" --fallback no-such-planner:1", "bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("uavbench: error: --fallback no-such-planner:1: unknown planner", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad")));
  // Without --queries there is nothing to fall back on.
  EXPECT_NE(run_cli("eval --policy " + dir.file("train") + " --fallback ompl-sst:1 --out " + dir.file("x")).exit_code, 0);
}

TEST(FallbackTeacher, OnlyAFirstPlannerThatTakesAPathIsWarmStarted) {
  EXPECT_TRUE(eval::DemonstrationTeacher("nlopt-slsqp:1").takes_warm_start());
  EXPECT_FALSE(eval::DemonstrationTeacher("ompl-sst:1").takes_warm_start());
  EXPECT_FALSE(eval::DemonstrationTeacher("ompl-sst:1+nlopt-slsqp:1").takes_warm_start());
  // A warm start the spec names itself is the user's.
  EXPECT_FALSE(eval::DemonstrationTeacher("nlopt-slsqp:1:warm_start=x.csv").takes_warm_start());
}

}  // namespace
}  // namespace uavbench
