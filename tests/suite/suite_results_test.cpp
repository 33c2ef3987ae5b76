#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "uavbench/env/io.hpp"
#include "uavbench/eval/suite_report.hpp"

namespace uavbench {
namespace {

// A learner trained with exploring_starts: its episodes from random starts
// are marked in curve.csv and do not count as the scene's successes.
TEST(SuiteResultsTest, TrainingSuccessesCountOnlyEpisodesFromTheScenesStart) {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("uavbench_results_test_" + std::to_string(::getpid()));
  const std::filesystem::path train = root / "cells" / "sacher" / "env2" / "seed-1" / "train";
  std::filesystem::create_directories(train);
  write_file_atomically((train.parent_path() / "cell.json").string(),
                        R"({"method": "sacher", "kind": "learner", "name": "sacher", "scene": "env2", "seed": 1})");
  write_file_atomically((train / "curve.csv").string(),
                        "episode,steps,return,success,collided,random_start,wall_s\n"
                        "1,200,-130,0,0,0,1\n2,40,-5,1,0,1,2\n3,150,-30,1,0,0,3\n4,30,-4,1,0,1,4\n");
  const std::vector<CellResult> results = read_suite_results(root.string());
  std::filesystem::remove_all(root);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].training_successes, 1);
  EXPECT_EQ(results[0].training_episodes, 4);
  EXPECT_EQ(results[0].scene_start_episodes, 2);
}

}  // namespace
}  // namespace uavbench
