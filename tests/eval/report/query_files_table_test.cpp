// A scene with several query files (docs/generalisation.md, "Several query
// files"): the first file's tables are the report's as they were with one
// file, and every further file gets the same tables of its own, with its
// name, its Wilson intervals, its easy/hard split and its time profile.
#include "uavbench/eval/report/generalisation_table.hpp"

#include <gtest/gtest.h>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/wilson_interval.hpp"

namespace uavbench::report {
namespace {

// `clean` of `queries` landed clean (the first ones; return -20, else -50),
// the first half easy, each answer taking answer_s.
CellResult cell(const std::string& method, const std::string& kind, const std::string& name, double time_limit_s,
                std::uint64_t seed, int queries, int clean, double answer_s, const std::string& query_file) {
  CellResult c;
  c.method = method;
  c.kind = kind;
  c.name = name;
  c.scene = "env2-random";
  c.seed = seed;
  c.has_queries = true;
  c.query_file = query_file;
  c.query_time_limit_s = kind == "planner" ? time_limit_s : CellResult::kMissing;
  for (int q = 0; q < queries; ++q) {
    c.query_clean.push_back(q < clean);
    c.query_returns.push_back(q < clean ? -20.0 : -50.0);
    c.query_answer_s.push_back(answer_s);
    c.query_track_rms.push_back(0.05);
    c.query_easy.push_back(q < queries / 2);
  }
  c.queries_answer_s_total = answer_s * queries;
  if (kind == "learner") c.training_wall_s = 1000.0;
  return c;
}

constexpr const char* kFirstFile = "/suites/queries/env2-random-200.csv";
constexpr const char* kSecondFile = "/suites/queries/env2-random-200-seed4517.csv";

// On the first file: a learner on two seeds and SST at two budgets.
std::vector<CellResult> first_file_cells() {
  return {cell("sacher", "learner", "sacher", 0.0, 1, 10, 9, 0.001, kFirstFile),
          cell("sacher", "learner", "sacher", 0.0, 2, 10, 8, 0.001, kFirstFile),
          cell("sst-0.2", "planner", "ompl-sst", 0.2, 1, 10, 6, 0.2, kFirstFile),
          cell("sst-1", "planner", "ompl-sst", 1.0, 1, 10, 10, 1.0, kFirstFile)};
}

// The same cells that answered a second file too: on it the learner's
// seed 2 lands 3 of 10 (3 easy ones) and SST plateaus at its cheaper budget.
std::vector<CellResult> with_second_file() {
  std::vector<CellResult> cells = first_file_cells();
  const int clean[] = {10, 3, 9, 9};
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const CellResult answers = cell(cells[i].method, cells[i].kind, cells[i].name, cells[i].query_time_limit_s, cells[i].seed, 10, clean[i],
                   cells[i].query_answer_s.front(), kSecondFile);
    cells[i].further_query_files.push_back(answers);
  }
  return cells;
}

TEST(QueryFilesTableTest, TheFirstFilesTablesAreAsWithOneFileAndTheSecondFollowsWithItsName) {
  GeneralisationCsv one_file, two_files;
  const std::string one = generalisation_section(first_file_cells(), &one_file);
  const std::string two = generalisation_section(with_second_file(), &two_files);
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(two.substr(0, one.size()), one);
  EXPECT_EQ(two_files.methods, one_file.methods);
  EXPECT_EQ(two_files.seeds, one_file.seeds);
  EXPECT_EQ(two_files.versus_planners, one_file.versus_planners);
  EXPECT_EQ(two_files.time_profiles, one_file.time_profiles);
  EXPECT_EQ(two_files.time_profile_break_even, one_file.time_profile_break_even);
  EXPECT_TRUE(one_file.further.empty());
  ASSERT_EQ(two_files.further.size(), 1u);
  const std::string second = two.substr(one.size());
  EXPECT_EQ(second.find("## Generalisation on query file 2 of each scene"), 0u) << second;
  EXPECT_NE(second.find("### env2-random: env2-random-200-seed4517.csv"), std::string::npos) << second;
  // The learner on the second file: 13 of 20, Wilson [43.3, 81.9].
  EXPECT_NE(second.find("| 65.0% (13/20) [43.3, 81.9] |"), std::string::npos) << second;
  const CsvTable table = CsvTable::parse(two_files.further[0].methods, "generalisation-2.csv");
  ASSERT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.text(0, "method"), "sacher");
  EXPECT_EQ(table.number(0, "all_clean"), 13);
  const RateInterval ci = wilson_interval(13, 20);
  EXPECT_DOUBLE_EQ(table.number(0, "all_ci95_low"), ci.low);
  EXPECT_DOUBLE_EQ(table.number(0, "all_ci95_high"), ci.high);
  EXPECT_EQ(table.number(0, "easy_clean"), 8);  // seed 1's 5 easy, seed 2's 3
  EXPECT_EQ(table.number(0, "hard_clean"), 5);  // seed 1's 5 hard, seed 2's none
  const CsvTable seeds = CsvTable::parse(two_files.further[0].seeds, "generalisation_seeds-2.csv");
  ASSERT_EQ(seeds.rows(), 2u);
  EXPECT_DOUBLE_EQ(seeds.number(1, "clean_rate"), 0.3);
}

TEST(QueryFilesTableTest, EachFileHasItsOwnTimeProfile) {
  GeneralisationCsv tables;
  generalisation_section(with_second_file(), &tables);
  // First file: 60% at 0.2 s is far below 100% at 1 s, so 1 s is the plateau;
  // second file: 90% at both, so the cheaper budget is.
  const CsvTable first = CsvTable::parse(tables.time_profiles, "time_profiles.csv");
  ASSERT_EQ(first.rows(), 2u);
  EXPECT_EQ(first.text(0, "plateau"), "false");
  EXPECT_EQ(first.text(1, "plateau"), "true");
  ASSERT_EQ(tables.further.size(), 1u);
  const CsvTable second = CsvTable::parse(tables.further[0].time_profiles, "time_profiles-2.csv");
  ASSERT_EQ(second.rows(), 2u);
  EXPECT_EQ(second.text(0, "method"), "sst-0.2");
  EXPECT_EQ(second.text(0, "plateau"), "true");
  EXPECT_EQ(second.number(0, "clean"), 9.0);
  const CsvTable versus = CsvTable::parse(tables.further[0].time_profile_break_even, "time_profile_break_even-2.csv");
  ASSERT_EQ(versus.rows(), 1u);
  EXPECT_EQ(versus.text(0, "plateau_method"), "sst-0.2");
}

TEST(QueryFilesTableTest, ACellWithoutTheFurtherFileIsLeftOutOfItsTables) {
  std::vector<CellResult> cells = with_second_file();
  cells[1].further_query_files.clear();  // the learner's seed 2 has not answered file 2 yet
  EXPECT_EQ(query_file_count(cells), 2u);
  const std::vector<CellResult> second = cells_on_query_file(cells, 2);
  ASSERT_EQ(second.size(), 3u);
  EXPECT_EQ(second[0].query_file, kSecondFile);
  GeneralisationCsv tables;
  generalisation_section(cells, &tables);
  ASSERT_EQ(tables.further.size(), 1u);
  const CsvTable table = CsvTable::parse(tables.further[0].methods, "generalisation-2.csv");
  EXPECT_EQ(table.number(0, "cells"), 1.0);
  EXPECT_EQ(table.number(0, "all_clean"), 10);
  EXPECT_EQ(query_file_count(first_file_cells()), 1u);
}

}  // namespace
}  // namespace uavbench::report
