// A suite that names a query file: each cell answers every query, and the
// report gets its generalisation table.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

std::string suite_text(const std::string& queries_line) {
  return "name: generalisation-smoke\n"
         "scenes: [env1-random]\n"
         "seeds: [1]\n"
         "learners:\n"
         "  - {agent: sacher, episodes: 3, set: {warmup_steps: 100}}\n"
         "planners:\n"
         "  - {planner: nlopt-slsqp, time_limit: 20}\n" +
         queries_line;
}

TEST(SuiteQueriesTest, EveryCellAnswersTheQueriesAndTheReportHasTheGeneralisationTable) {
  TempDir dir;
  ASSERT_EQ(run_cli("queries --scene env1-random --count 5 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  write_file_atomically(dir.file("suite.yaml"), suite_text("queries: {env1-random: q.csv}\n"));
  const CliRun r = run_cli("suite " + dir.file("suite.yaml") + " --out " + dir.file("out") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* cell : {"cells/sacher/env1-random/seed-1", "cells/nlopt-slsqp/env1-random/seed-1"}) {
    const fs::path d = fs::path(dir.file("out")) / cell;
    ASSERT_TRUE(fs::exists(d / "queries" / "queries.json")) << cell;
    const auto summary = nlohmann::json::parse(read_file((d / "queries" / "queries.json").string()));
    EXPECT_EQ(summary["queries"], 5) << cell;
    EXPECT_EQ(summary["query_file"], dir.file("q.csv")) << cell;
    const auto record = nlohmann::json::parse(read_file((d / "cell.json").string()));
    EXPECT_EQ(record["status"], "finished") << cell;
    ASSERT_EQ(record["steps"].size(), 3u) << cell;
    EXPECT_EQ(record["steps"][2]["step"], "queries") << cell;
  }
  const std::string report = read_file(dir.file("out/report.md"));
  EXPECT_NE(report.find("## Generalisation"), std::string::npos);
  EXPECT_NE(report.find("reference planner: nlopt-slsqp"), std::string::npos);
  const CsvTable table = CsvTable::read(dir.file("out/tables/generalisation.csv"));
  ASSERT_EQ(table.rows(), 2u);
  EXPECT_EQ(table.text(0, "method"), "sacher");
  EXPECT_EQ(table.number(0, "queries"), 5.0);
  EXPECT_GT(table.number(0, "paid_s"), 0.0);
  EXPECT_EQ(table.text(1, "method"), "nlopt-slsqp");
  EXPECT_EQ(CsvTable::read(dir.file("out/tables/generalisation_seeds.csv")).rows(), 1u);
}

TEST(SuiteQueriesTest, AQueryFileForAnotherSceneOrOfAnotherSceneIsRefusedUpFront) {
  TempDir dir;
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  write_file_atomically(dir.file("a.yaml"), suite_text("queries: {env2-random: q.csv}\n"));
  const CliRun not_a_scene = run_cli("suite " + dir.file("a.yaml") + " --out " + dir.file("a"));
  EXPECT_EQ(not_a_scene.exit_code, 2);
  EXPECT_NE(not_a_scene.err.find("queries.env2-random"), std::string::npos) << not_a_scene.err;
  EXPECT_FALSE(fs::exists(dir.file("a/cells")));
  write_file_atomically(dir.file("b.yaml"), suite_text("queries: {env1-random: missing.csv}\n"));
  EXPECT_EQ(run_cli("suite " + dir.file("b.yaml") + " --out " + dir.file("b")).exit_code, 2);
  ASSERT_EQ(run_cli("queries --scene env2-random --count 3 --seed 1 --out " + dir.file("q2.csv")).exit_code, 0);
  write_file_atomically(dir.file("c.yaml"), "name: c\nscenes: [env2-random]\nseeds: [1]\n"
                                            "planners:\n  - {planner: nlopt-slsqp, time_limit: 5}\n"
                                            "queries: {env2-random: q.csv}\n");
  const CliRun other = run_cli("suite " + dir.file("c.yaml") + " --out " + dir.file("c"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("of scene 'env2-random'"), std::string::npos) << other.err;
}

// yaml-cpp keeps both keys of a map; the second file would have replaced
// the first without a word.
TEST(SuiteQueriesTest, AQueryFileGivenTwiceForOneSceneIsRefused) {
  TempDir dir;
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed 2 --out " + dir.file("r.csv")).exit_code, 0);
  write_file_atomically(dir.file("a.yaml"), suite_text("queries: {env1-random: q.csv, env1-random: r.csv}\n"));
  const CliRun r = run_cli("suite " + dir.file("a.yaml") + " --out " + dir.file("a"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("field 'queries.env1-random': given twice"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("a")));
}

}  // namespace
}  // namespace uavbench
