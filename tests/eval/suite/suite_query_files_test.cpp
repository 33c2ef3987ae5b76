// A scene with several query files (docs/suites.md, "Queries"): the first
// file is answered as a single one is, each further file K in a step of its
// own (queries-K/), and adding a file to a suite runs only its steps in the
// finished cells.
#include <algorithm>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/suite/cell_runner.hpp"
#include "uavbench/eval/suite/cell_steps.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

std::string suite_text(const std::string& queries_line, const std::string& learner_extra = "") {
  return "name: query-files\n"
         "scenes: [env1-random]\n"
         "seeds: [1]\n"
         "learners:\n"
         "  - {agent: sacher, episodes: 3, set: {warmup_steps: 100}" + learner_extra + "}\n"
         "planners:\n"
         "  - {planner: nlopt-slsqp, time_limit: 5}\n" +
         queries_line;
}

void make_queries(const TempDir& dir, const std::string& name, int seed) {
  ASSERT_EQ(run_cli("queries --scene env1-random --count 3 --seed " + std::to_string(seed) + " --out " + dir.file(name)).exit_code, 0);
}

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(read_file(file.string())); }

const char* const kCells[] = {"cells/sacher/env1-random/seed-1", "cells/nlopt-slsqp/env1-random/seed-1"};

TEST(SuiteQueryFilesTest, AddingAFileRunsOnlyItsStepsAndKeepsTheFirstFilesCellsAndTables) {
  TempDir dir;
  make_queries(dir, "q.csv", 1);
  make_queries(dir, "r.csv", 2);
  const std::string suite = dir.file("suite.yaml");
  const std::string out = dir.file("out");
  write_file_atomically(suite, suite_text("queries: {env1-random: q.csv}\n"));
  const CliRun first = run_cli("suite " + suite + " --out " + out + " --jobs 2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string first_table = read_file(out + "/tables/generalisation.csv");
  std::map<std::string, std::string> cell_json, answers;
  std::map<std::string, fs::file_time_type> made_at;
  for (const char* cell : kCells) {
    cell_json[cell] = read_file(out + "/" + cell + "/cell.json");
    answers[cell] = read_file(out + "/" + cell + "/queries/queries.json");
    made_at[cell] = fs::last_write_time(fs::path(out) / cell / "eval" / "summary.json");
  }

  // The list form of the same one file is the same suite: nothing runs.
  write_file_atomically(suite, suite_text("queries: {env1-random: [q.csv]}\n"));
  const CliRun same = run_cli("suite " + suite + " --out " + out + " --resume --no-report");
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("cells: 2 (0 run now, 2 kept from before, 0 failed)"), std::string::npos) << same.out;

  // A second file: each cell answers it in queries-2/, and nothing else runs.
  write_file_atomically(suite, suite_text("queries: {env1-random: [q.csv, r.csv]}\n"));
  const CliRun added = run_cli("suite " + suite + " --out " + out + " --resume");
  ASSERT_EQ(added.exit_code, 0) << added.err;
  EXPECT_NE(added.out.find("cells: 2 (2 run now, 0 kept from before, 0 failed)"), std::string::npos) << added.out;
  for (const char* cell : kCells) {
    const fs::path d = fs::path(out) / cell;
    EXPECT_EQ(read_file((d / "queries" / "queries.json").string()), answers[cell]) << cell;
    EXPECT_EQ(fs::last_write_time(d / "eval" / "summary.json"), made_at[cell]) << cell;
    const nlohmann::json before = nlohmann::json::parse(cell_json[cell]);
    const nlohmann::json after = json_of(d / "cell.json");
    ASSERT_EQ(after["steps"].size(), before["steps"].size() + 1) << cell;
    for (std::size_t i = 0; i < before["steps"].size(); ++i) EXPECT_EQ(after["steps"][i], before["steps"][i]) << cell;
    EXPECT_EQ(after["steps"].back()["step"], "queries-2") << cell;
    EXPECT_TRUE(after["steps"].back().contains("inputs_digest")) << cell;
    EXPECT_EQ(after["config"], before["config"]) << cell;
    const nlohmann::json second = json_of(d / "queries-2" / "queries.json");
    EXPECT_EQ(second["query_file"], dir.file("r.csv")) << cell;
    EXPECT_EQ(second["queries"], 3) << cell;
  }
  EXPECT_EQ(read_file(out + "/tables/generalisation.csv"), first_table);
  const CsvTable second_table = CsvTable::read(out + "/tables/generalisation-2.csv");
  ASSERT_EQ(second_table.rows(), 2u);
  EXPECT_EQ(second_table.number(0, "queries"), 3.0);
  const std::string report = read_file(out + "/report.md");
  EXPECT_NE(report.find("## Generalisation on query file 2 of each scene"), std::string::npos) << report;
  EXPECT_NE(report.find("### env1-random: r.csv"), std::string::npos) << report;

  // Answered: a resume keeps it.
  const CliRun again = run_cli("suite " + suite + " --out " + out + " --resume --no-report");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("(0 run now, 2 kept from before"), std::string::npos) << again.out;

  // The second file edited: its answers are of other queries, refused.
  make_queries(dir, "r.csv", 3);
  const CliRun edited = run_cli("suite " + suite + " --out " + out + " --resume --no-report");
  EXPECT_EQ(edited.exit_code, 2);
  EXPECT_NE(edited.err.find("queries-2: answered a query file other than the suite's"), std::string::npos) << edited.err;
}

TEST(SuiteQueryFilesTest, AnEmptyListAMissingFileOrAFileListedTwiceIsOneErrorNamingTheField) {
  TempDir dir;
  make_queries(dir, "q.csv", 1);
  const std::pair<const char*, const char*> cases[] = {
      {"queries: {env1-random: []}\n", "field 'queries.env1-random': an empty list"},
      {"queries: {env1-random: [q.csv, missing.csv]}\n", "field 'queries.env1-random[1]'"},
      {"queries: {env1-random: [q.csv, ./q.csv]}\n", "field 'queries.env1-random[1]': '"},
  };
  for (const auto& [line, expected] : cases) {
    write_file_atomically(dir.file("a.yaml"), suite_text(line));
    const CliRun r = run_cli("suite " + dir.file("a.yaml") + " --out " + dir.file("a"));
    EXPECT_EQ(r.exit_code, 2) << line;
    EXPECT_NE(r.err.find(expected), std::string::npos) << line << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("a"))) << line;
  }
  write_file_atomically(dir.file("b.yaml"), suite_text("queries: {env1-random: [q.csv, ./q.csv]}\n"));
  EXPECT_NE(run_cli("suite " + dir.file("b.yaml") + " --out " + dir.file("b")).err.find("is listed twice (also queries.env1-random[0])"),
            std::string::npos);
}

TEST(SuiteQueryFilesTest, TheHelpSaysAScenesQueriesMayBeAList) {
  const CliRun help = run_cli("suite --help");
  ASSERT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("{SCENE: [FILE, FILE2, ...]}"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("file K into queries-K/"), std::string::npos) << help.out;
}

TEST(SuiteQueryFilesTest, EachFurtherFileIsAStepOfItsOwnWithItsFallbackStep) {
  EXPECT_EQ(queries_step_files(1, false).step, kQueriesStep);
  EXPECT_EQ(queries_step_files(1, true).step, kQueriesFallbackStep);
  EXPECT_EQ(queries_step_files(2, false).step, "queries-2");
  EXPECT_EQ(queries_step_files(3, true).step, "queries-3-fallback");
  EXPECT_EQ(queries_step_files(2, true).summary("cell"), fs::path("cell/queries-2-fallback/queries.json"));

  QueriesStep answer;
  answer.scene = "env1-random";
  answer.query_file = "r.csv";
  answer.fallback = "nlopt-slsqp:1";
  answer.file_number = 2;
  const std::vector<std::string> argv = step_argv("uavbench", {"queries-2-fallback", answer, "", std::nullopt});
  const auto out = std::find(argv.begin(), argv.end(), "--out");
  ASSERT_NE(out, argv.end());
  EXPECT_EQ(*(out + 1), "queries-2-fallback");

  // A finished learner cell with a fallback that answered the first file:
  // the second file's two steps are what it has left to run.
  TempDir dir;
  make_queries(dir, "q.csv", 1);
  make_queries(dir, "r.csv", 2);
  write_file_atomically(dir.file("suite.yaml"),
                        suite_text("queries: {env1-random: [q.csv, r.csv]}\n", ", fallback: nlopt-slsqp:1"));
  const SuiteSpec spec = load_suite(dir.file("suite.yaml"));
  ASSERT_EQ(spec.queries.at("env1-random").size(), 2u);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  const fs::path cell_dir = fs::path(dir.file("out")) / cells.front().dir;
  EXPECT_TRUE(further_query_steps(spec, cells.front(), cell_dir).to_run.empty());  // not finished: runs whole
  CellRecord record = cell_record(spec, cells.front(), "finished");
  for (const char* step : {"train", "eval", "queries", "queries-fallback"}) record.steps.push_back({step, {}, 0, 1.0, std::nullopt});
  fs::create_directories(cell_dir);
  write_file_atomically(kCellRecordFile.in_cell(cell_dir).string(), cell_file_text(record));
  const FurtherQuerySteps further = further_query_steps(spec, cells.front(), cell_dir);
  EXPECT_EQ(further.to_run, (std::vector<std::string>{"queries-2", "queries-2-fallback"}));
  EXPECT_TRUE(further.changed.empty());
  EXPECT_FALSE(is_complete(spec, cells.front(), dir.file("out")));
}

}  // namespace
}  // namespace uavbench
