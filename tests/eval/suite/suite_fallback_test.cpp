// A suite learner with `fallback: TEACHER`: its cells answer the queries a
// second time with the planner behind the policy (queries-fallback/), and
// the generalisation report gets its LABEL+fallback row, whose time and
// compute count the planner.
#include <algorithm>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

std::string suite_text(const std::string& learner_fallback, const std::string& queries_line) {
  return "name: fallback-smoke\n"
         "scenes: [env1-random]\n"
         "seeds: [1]\n"
         "learners:\n"
         "  - {agent: sacher, episodes: 2, set: {warmup_steps: 100}" + learner_fallback + "}\n"
         "  - {agent: sac, episodes: 2, set: {warmup_steps: 100}}\n"
         "planners:\n"
         "  - {planner: nlopt-slsqp, time_limit: 5}\n" +
         queries_line;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

TEST(SuiteFallbackTest, ALearnerWithAFallbackAnswersTheQueriesTwiceAndTheReportCountsThePlanner) {
  testing::TempDir dir;
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  write_file_atomically(dir.file("suite.yaml"), suite_text(", fallback: nlopt-slsqp:5", "queries: {env1-random: q.csv}\n"));
  const testing::CliRun r = run_cli("suite " + dir.file("suite.yaml") + " --out " + dir.file("out") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path cell = fs::path(dir.file("out")) / "cells/sacher/env1-random/seed-1";
  const auto record = nlohmann::json::parse(read_file((cell / "cell.json").string()));
  ASSERT_EQ(record["steps"].size(), 4u);
  EXPECT_EQ(record["steps"][2]["step"], "queries");
  EXPECT_EQ(record["steps"][3]["step"], "queries-fallback");
  const std::vector<std::string> argv = record["steps"][3]["argv"];
  const auto flag = std::find(argv.begin(), argv.end(), "--fallback");
  ASSERT_NE(flag, argv.end());
  EXPECT_EQ(*(flag + 1), "nlopt-slsqp:5");
  EXPECT_EQ(*(std::find(argv.begin(), argv.end(), "--out") + 1), "queries-fallback");
  // In config.json with a fallback, absent without one (older cells keep theirs).
  EXPECT_EQ(nlohmann::json::parse(read_file((cell / "config.json").string()))["fallback"], "nlopt-slsqp:5");
  const fs::path sac = fs::path(dir.file("out")) / "cells/sac/env1-random/seed-1";
  EXPECT_FALSE(nlohmann::json::parse(read_file((sac / "config.json").string())).contains("fallback"));
  EXPECT_FALSE(fs::exists(sac / "queries-fallback"));
  EXPECT_EQ(nlohmann::json::parse(read_file((sac / "cell.json").string()))["steps"].size(), 3u);

  // The policy alone stays in queries/ (no source column); the fallback's answers are the others.
  EXPECT_FALSE(CsvTable::read((cell / "queries/queries.csv").string()).has_column("source"));
  const auto fallback = nlohmann::json::parse(read_file((cell / "queries-fallback/queries.json").string()));
  ASSERT_TRUE(fallback.contains("fallback"));
  const CsvTable answers = CsvTable::read((cell / "queries-fallback/queries.csv").string());
  ASSERT_EQ(answers.rows(), 3u);
  const CsvTable table = CsvTable::read(dir.file("out/tables/generalisation.csv"));
  ASSERT_EQ(table.rows(), 4u);
  EXPECT_EQ(table.text(0, "method"), "sacher");
  EXPECT_EQ(table.text(1, "method"), "sacher+fallback");  // after its learner, before the next method
  EXPECT_EQ(table.text(2, "method"), "sac");
  EXPECT_EQ(table.text(3, "method"), "nlopt-slsqp");
  EXPECT_EQ(table.text(1, "kind"), "learner");
  EXPECT_EQ(table.number(1, "queries"), 3.0);
  EXPECT_NEAR(table.number(1, "clean_rate"), fallback["clean"].get<double>() / 3.0, 1e-12);
  // Time per query: the whole answer, flight, replay and planning.
  EXPECT_NEAR(table.number(1, "answer_s_median"), median(answers.numbers("answer_s")), 1e-9);
  // Paid: the same training, plus every second the planner spent.
  const double planner_s = fallback["fallback"]["planner_s_total"];
  EXPECT_GT(fallback["fallback"]["asked"].get<int>(), 0);  // two episodes teach no landing
  EXPECT_GT(planner_s, 0.0);
  EXPECT_NEAR(table.number(1, "paid_s"), table.number(0, "paid_s") + planner_s, 1e-9);
  const CsvTable seeds = CsvTable::read(dir.file("out/tables/generalisation_seeds.csv"));
  ASSERT_EQ(seeds.rows(), 3u);
  EXPECT_EQ(seeds.text(1, "method"), "sacher+fallback");
  EXPECT_NEAR(seeds.number(1, "training_s"), seeds.number(0, "training_s") + planner_s, 1e-9);
  EXPECT_NE(read_file(dir.file("out/report.md")).find("*LABEL+fallback*"), std::string::npos);
  // The figure's bars have the row too.
  EXPECT_NE(read_file(dir.file("out/figures/data/generalisation_env1-random.dat")).find("\"sacher+fallback\""), std::string::npos);
}

TEST(SuiteFallbackTest, AFallbackOnASceneWithoutQueriesOrABadTeacherIsRefusedUpFront) {
  testing::TempDir dir;
  write_file_atomically(dir.file("a.yaml"), suite_text(", fallback: nlopt-slsqp:5", ""));
  const testing::CliRun no_queries = run_cli("suite " + dir.file("a.yaml") + " --out " + dir.file("a"));
  EXPECT_EQ(no_queries.exit_code, 2);
  EXPECT_NE(no_queries.err.find("field 'learners[0].fallback': a fallback answers queries, and env1-random has no query file"),
            std::string::npos)
      << no_queries.err;
  EXPECT_FALSE(fs::exists(dir.file("a")));
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  write_file_atomically(dir.file("b.yaml"), suite_text(", fallback: no-such-planner", "queries: {env1-random: q.csv}\n"));
  const testing::CliRun unknown = run_cli("suite " + dir.file("b.yaml") + " --out " + dir.file("b"));
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("field 'learners[0].fallback': "), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("no-such-planner"), std::string::npos) << unknown.err;
  EXPECT_EQ(std::count(unknown.err.begin(), unknown.err.end(), '\n'), 1) << unknown.err;
  EXPECT_FALSE(fs::exists(dir.file("b")));
}

}  // namespace
}  // namespace uavbench
