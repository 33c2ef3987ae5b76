// `uavbench queries`, `plan --queries` and `eval --policy --queries`, run as
// a user runs them: the same file from the same seed, and every query scored
// exactly as a single rollout of its path in the query's scene scores it.
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

TEST(QueriesCommandTest, TheSameSeedWritesTheSameFile) {
  TempDir dir;
  ASSERT_EQ(run_cli("queries --scene env2-random --count 30 --seed 4 --out " + dir.file("a.csv")).exit_code, 0);
  ASSERT_EQ(run_cli("queries --scene env2-random --count 30 --seed 4 --out " + dir.file("b.csv")).exit_code, 0);
  ASSERT_EQ(run_cli("queries --scene env2-random --count 30 --seed 5 --out " + dir.file("c.csv")).exit_code, 0);
  const std::string a = read_file(dir.file("a.csv"));
  EXPECT_EQ(a, read_file(dir.file("b.csv")));
  EXPECT_NE(a, read_file(dir.file("c.csv")));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 31);
  EXPECT_EQ(read_queries_csv(dir.file("a.csv")), draw_queries(load_scene("env2-random"), 30, 4));
}

TEST(QueriesCommandTest, AFixedSceneOrACountBelowOneIsOneClearError) {
  TempDir dir;
  const CliRun fixed = run_cli("queries --scene env1 --count 5 --out " + dir.file("q.csv"));
  EXPECT_EQ(fixed.exit_code, 2);
  EXPECT_NE(fixed.err.find("one start and one goal"), std::string::npos) << fixed.err;
  EXPECT_EQ(std::count(fixed.err.begin(), fixed.err.end(), '\n'), 1) << fixed.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("q.csv")));
  EXPECT_NE(run_cli("queries --scene env1-random --count 0 --out " + dir.file("q.csv")).exit_code, 0);
}

// The block of paths.csv that belongs to `query`, as a path file.
std::string path_of_query(const std::string& paths_csv, int query) {
  std::string text = "t,x,y,z,psi,psi_dot,tau\n";
  std::size_t line = paths_csv.find('\n') + 1;
  const std::string prefix = std::to_string(query) + ",";
  while (line < paths_csv.size()) {
    const std::size_t end = paths_csv.find('\n', line);
    if (paths_csv.compare(line, prefix.size(), prefix) == 0) text += paths_csv.substr(line + prefix.size(), end - line - prefix.size() + 1);
    line = end + 1;
  }
  return text;
}

// Each row of OUT/queries.csv against `rollout` of that query's path in the
// scene fixed at the query.
void expect_rows_match_single_rollouts(const TempDir& dir, const std::string& scene_name, const std::string& query_file,
                                       const std::string& out) {
  const Scene scene = load_scene(scene_name);
  const std::vector<Query> queries = read_queries_csv(query_file);
  const CsvTable rows = CsvTable::read(out + "/queries.csv");
  ASSERT_EQ(rows.rows(), queries.size());
  const std::string paths = read_file(out + "/paths.csv");
  for (const Query& q : queries) {
    const std::size_t row = static_cast<std::size_t>(q.id);
    if (rows.text(row, "answered") != "1") continue;
    // Names built by appending: GCC 12 warns falsely (-Wrestrict) on "q" + std::string.
    const std::string scene_file = dir.file(std::to_string(q.id) + "-scene.yaml");
    const std::string path_file = dir.file(std::to_string(q.id) + "-path.csv");
    write_file_atomically(scene_file, scene_to_yaml(scene_for_query(scene, q)));
    write_file_atomically(path_file, path_of_query(paths, q.id));
    const CliRun single = run_cli("rollout --scene " + scene_file + " --actions " + path_file);
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const auto rollout = nlohmann::json::parse(single.out);
    EXPECT_EQ(rows.number(row, "return"), rollout["return"].get<double>()) << "query " << q.id;
    EXPECT_EQ(rows.number(row, "steps"), rollout["steps"].get<double>()) << "query " << q.id;
    EXPECT_EQ(rows.text(row, "landed") == "1", rollout["landed"].get<bool>()) << "query " << q.id;
    EXPECT_EQ(rows.text(row, "clean") == "1", rollout["clean"].get<bool>()) << "query " << q.id;
  }
}

TEST(QueriesCommandTest, PlanOverQueriesScoresWhatSingleRolloutsOfItsPathsScore) {
  TempDir dir;
  ASSERT_EQ(run_cli("queries --scene env2-random --count 4 --seed 9 --out " + dir.file("q.csv")).exit_code, 0);
  const CliRun r = run_cli("plan --planner nlopt-slsqp --scene env2-random --queries " + dir.file("q.csv") +
                           " --time-limit 20 --out " + dir.file("plan"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(read_file(dir.file("plan/queries.json")));
  EXPECT_EQ(nlohmann::json::parse(r.out), summary);
  EXPECT_EQ(summary["queries"], 4);
  EXPECT_EQ(summary["method"], "planner");
  EXPECT_EQ(summary["source"], "nlopt-slsqp");
  EXPECT_GE(summary["answered"].get<int>(), 3);
  EXPECT_GT(summary["answer_s_median"].get<double>(), 0.0);
  EXPECT_GT(summary["track_rms_pos_mean"].get<double>(), 0.0);
  expect_rows_match_single_rollouts(dir, "env2-random", dir.file("q.csv"), dir.file("plan"));
  // A planning run of one query's scene, with that query's seed, is the same answer.
  const Query q1 = read_queries_csv(dir.file("q.csv"))[1];
  write_file_atomically(dir.file("one.yaml"), scene_to_yaml(scene_for_query(load_scene("env2-random"), q1)));
  const CliRun one = run_cli("plan --planner nlopt-slsqp --scene " + dir.file("one.yaml") + " --seed 1 --time-limit 20 --out " +
                             dir.file("one"));
  const CsvTable rows = CsvTable::read(dir.file("plan/queries.csv"));
  if (rows.text(1, "answered") == "1") {
    ASSERT_TRUE(std::filesystem::exists(dir.file("one/path.csv"))) << one.err;
    EXPECT_EQ(nlohmann::json::parse(one.out)["return"].get<double>(), rows.number(1, "return"));
  }
}

TEST(QueriesCommandTest, EvalOverQueriesScoresWhatSingleRolloutsOfItsFlightsScore) {
  TempDir dir;
  ASSERT_EQ(run_cli("train --agent sacher --scene env1-random --episodes 3 --seed 2 --quiet --set warmup_steps=100 --out " +
                    dir.file("train"))
                .exit_code,
            0);
  ASSERT_EQ(run_cli("queries --scene env1-random --count 6 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  const CliRun r = run_cli("eval --policy " + dir.file("train") + " --queries " + dir.file("q.csv") + " --out " + dir.file("eval"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("note:"), std::string::npos) << r.err;  // trained on the queries' own scene
  const auto summary = nlohmann::json::parse(read_file(dir.file("eval/queries.json")));
  EXPECT_EQ(summary["queries"], 6);
  EXPECT_EQ(summary["answered"], 6);  // a policy always flies
  EXPECT_EQ(summary["method"], "policy");
  expect_rows_match_single_rollouts(dir, "env1-random", dir.file("q.csv"), dir.file("eval"));
}

TEST(QueriesCommandTest, APolicyTrainedOnOneStartAndGoalAnswersQueriesAndSaysSo) {
  TempDir dir;
  ASSERT_EQ(run_cli("train --agent sac --scene env1 --episodes 2 --seed 2 --quiet --set warmup_steps=100 --out " +
                    dir.file("train"))
                .exit_code,
            0);
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  // Its own scene has no room for these queries: one clear error.
  const CliRun own = run_cli("eval --policy " + dir.file("train") + " --queries " + dir.file("q.csv") + " --out " + dir.file("a"));
  EXPECT_EQ(own.exit_code, 2);
  EXPECT_NE(own.err.find("of scene 'env1'"), std::string::npos) << own.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("a/queries.json")));
  const CliRun r = run_cli("eval --policy " + dir.file("train") + " --scene env1-random --queries " + dir.file("q.csv") +
                           " --out " + dir.file("b"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: the policy was trained on env1, which has one start and one goal"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir.file("b/queries.json")))["queries"], 3);
  expect_rows_match_single_rollouts(dir, "env1-random", dir.file("q.csv"), dir.file("b"));
}

TEST(QueriesCommandTest, QueriesNeedAPolicyOrAPlannerAndTheirOwnScene) {
  TempDir dir;
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed 1 --out " + dir.file("q.csv")).exit_code, 0);
  EXPECT_NE(run_cli("eval --path x.csv --scene env1 --queries " + dir.file("q.csv") + " --out " + dir.file("e")).exit_code, 0);
  const CliRun other = run_cli("plan --planner nlopt-slsqp --scene env2-random --queries " + dir.file("q.csv") + " --out " +
                               dir.file("p"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("of scene 'env2-random'"), std::string::npos) << other.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("p")));
}

}  // namespace
}  // namespace uavbench
