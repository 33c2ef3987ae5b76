#include "uavbench/planners/plan_bench.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/config.h>

#include "uavbench/core/error.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

int count_fields(const std::string& run_line) {
  int n = 0;
  for (std::size_t at = run_line.find("; "); at != std::string::npos; at = run_line.find("; ", at + 2)) ++n;
  return n;
}

PlanBenchConfig two_planners() {
  PlanBenchConfig config;
  config.scene = load_scene("env2");
  config.planners = {"ompl-est", "ompl-rrt"};
  config.runs = 2;
  config.time_limit_s = 20.0;  // both stop at their first landing path
  config.seed = 4;
  return config;
}

// The log follows ompl::tools::Benchmark's layout, which
// ompl_benchmark_statistics.py parses line by line: walk it the same way.
TEST(PlanBenchTest, LogHasOmplLayoutWithOurExtraProperties) {
  const PlanBenchConfig config = two_planners();
  const PlanBenchResult result = run_plan_bench(config);
  ASSERT_EQ(result.runs.size(), 4u);
  EXPECT_EQ(result.runs[2].planner, "ompl-rrt");
  EXPECT_EQ(result.runs[3].seed, 5u);

  const std::vector<std::string> lines = lines_of(ompl_benchmark_log(config, result));
  std::size_t i = 0;
  EXPECT_EQ(lines[i++], "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                           "." + std::to_string(OMPL_PATCH_VERSION));
  EXPECT_EQ(lines[i++], "Experiment uavbench-env2");
  EXPECT_EQ(lines[i++], "1 experiment properties");
  EXPECT_EQ(lines[i++], "scene TEXT = env2");
  EXPECT_EQ(lines[i++].rfind("Running on ", 0), 0u);
  EXPECT_EQ(lines[i++].rfind("Starting at ", 0), 0u);
  ASSERT_EQ(lines[i++], "<<<|");
  while (lines[i] != "|>>>") ++i;
  ++i;
  ASSERT_EQ(lines[i++], "<<<|");
  while (lines[i] != "|>>>") ++i;
  ++i;
  EXPECT_EQ(lines[i++], "4 is the random seed");
  EXPECT_EQ(lines[i++], "20 seconds per run");
  EXPECT_EQ(lines[i++], "0 MB per run");
  EXPECT_EQ(lines[i++], "2 runs per planner");
  EXPECT_NE(lines[i++].find("seconds spent to collect the data"), std::string::npos);
  EXPECT_EQ(lines[i++], "1 enum type");
  EXPECT_EQ(lines[i++].rfind("status|", 0), 0u);
  EXPECT_EQ(lines[i++], "2 planners");
  for (const std::string& planner : config.planners) {
    EXPECT_EQ(lines[i++], planner);
    const int common = std::stoi(lines[i++]);
    i += common;
    const int properties = std::stoi(lines[i++]);
    std::vector<std::string> names(lines.begin() + i, lines.begin() + i + properties);
    i += properties;
    for (const char* wanted : {"time REAL", "solved BOOLEAN", "status ENUM", "solution length REAL", "return REAL",
                               "success BOOLEAN", "min clearance REAL", "time to first solution REAL"}) {
      EXPECT_NE(std::find(names.begin(), names.end(), wanted), names.end()) << wanted;
    }
    // Planner Arena's experiments table has a "seed" column of its own.
    EXPECT_NE(std::find(names.begin(), names.end(), "run seed INTEGER"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "seed INTEGER"), names.end());
    EXPECT_EQ(lines[i++], "2 runs");
    for (int run = 0; run < 2; ++run) EXPECT_EQ(count_fields(lines[i++]), properties);
    EXPECT_EQ(lines[i++], ".");
  }
  EXPECT_EQ(i, lines.size());
}

TEST(PlanBenchTest, CsvHasOneRowPerRunWithReplayedScores) {
  const PlanBenchConfig config = two_planners();
  const PlanBenchResult result = run_plan_bench(config);
  const std::vector<std::string> lines = lines_of(plan_bench_csv(result));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("planner,seed,status,", 0), 0u);
  EXPECT_EQ(lines[1].rfind("ompl-est,4,exact,", 0), 0u) << lines[1];
}

TEST(PlanBenchTest, SettingsApplyToThePlannersThatHaveThem) {
  EXPECT_EQ(make_configured_planner("ompl-sst", {"goal_bias=0.2", "ompl-rrt:directed_samples=3"})
                ->settings()
                .get("goal_bias"),
            "0.2");
  EXPECT_EQ(make_configured_planner("ompl-rrt", {"ompl-rrt:directed_samples=3"})->settings().get("directed_samples"),
            "3");
  PlanBenchConfig config = two_planners();
  config.settings = {"no_such_setting=1"};
  EXPECT_THROW(run_plan_bench(config), InputError);
}

}  // namespace
}  // namespace uavbench
