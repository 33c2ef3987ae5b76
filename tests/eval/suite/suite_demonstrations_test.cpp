// Learners with demonstrations in a suite (docs/learners.md, "Demonstrations").
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"
#include "uavbench/core/cell_files.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/eval/suite/cell_steps.hpp"
#include "uavbench/eval/suite/suite_file.hpp"
#include "uavbench/eval/suite/suite_results.hpp"

namespace uavbench {
namespace {

using testing::TempDir;

TEST(SuiteDemonstrationsTest, ALearnerEntryTakesDemonstrationsAndItsLabelSaysWhatItLearnedFrom) {
  TempDir dir;
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", R"(name: t
scenes: [env2]
seeds: [1]
learners:
  - {agent: sacher, episodes: 10, demonstrations: [planner:nlopt-slsqp, demo.csv]}
  - {agent: sacher, episodes: 10, demonstrations: [planner:ompl-rrt:2], label: taught}
  - {agent: sacher, episodes: 10}
)"));
  ASSERT_EQ(spec.methods.size(), 3u);
  EXPECT_EQ(spec.methods[0].label, "sacher+nlopt-slsqp+demo");
  ASSERT_EQ(spec.methods[0].demonstrations.size(), 2u);
  EXPECT_EQ(spec.methods[0].demonstrations[0], "planner:nlopt-slsqp");
  EXPECT_EQ(spec.methods[0].demonstrations[1], dir.file("demo.csv"));  // beside the suite file
  EXPECT_EQ(spec.methods[1].label, "taught");
  EXPECT_EQ(spec.methods[2].label, "sacher");
  EXPECT_TRUE(spec.methods[2].demonstrations.empty());
}

TEST(SuiteDemonstrationsTest, BadDemonstrationsAreRefusedWithTheField) {
  TempDir dir;
  for (const char* demos : {"[planner:nope]", "[planner:]", "planner:nlopt-slsqp"}) {
    const std::string file = dir.write("suite.yaml", std::string("name: t\nscenes: [env2]\nseeds: [1]\nlearners:\n"
                                                                 "  - {agent: sacher, episodes: 1, demonstrations: ") +
                                                         demos + "}\n");
    try {
      load_suite(file);
      ADD_FAILURE() << demos << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("learners[0].demonstrations"), std::string::npos) << e.what();
    }
  }
}

TEST(SuiteDemonstrationsTest, TheTrainStepPassesThemOnAndTheConfigRecordsThem) {
  TrainStep train{"sacher", "env2", 10, 1, false, {"batch_size=32"}, {"planner:nlopt-slsqp"}};
  const std::vector<std::string> argv = step_argv("uavbench", {"train", train, "train/path.csv"});
  const auto at = std::find(argv.begin(), argv.end(), "--demonstrations");
  ASSERT_NE(at, argv.end());
  EXPECT_EQ(*(at + 1), "planner:nlopt-slsqp");
  // A resumed run keeps those it started with.
  train.resume = true;
  const std::vector<std::string> resumed = step_argv("uavbench", {"train", train, "train/path.csv"});
  EXPECT_EQ(std::find(resumed.begin(), resumed.end(), "--demonstrations"), resumed.end());
  // config.json: the demonstrations, absent without.
  CellConfig config{"sacher", {}, 10, std::nullopt, {"planner:nlopt-slsqp"}};
  const nlohmann::json j = config;
  EXPECT_EQ(j.at("demonstrations").get<std::vector<std::string>>(), config.demonstrations);
  EXPECT_EQ(j.get<CellConfig>(), config);
  EXPECT_FALSE(nlohmann::json(CellConfig{"sacher", {}, 10, std::nullopt, {}}).contains("demonstrations"));
}

TEST(SuiteDemonstrationsTest, ALearnersComputeTimeIncludesItsPlannersTime) {
  CellResult r;
  r.kind = "learner";
  r.training_wall_s = 100.0;
  r.demonstration_planning_s = 10.0;
  EXPECT_DOUBLE_EQ(r.compute_time_s(), 110.0);
}

}  // namespace
}  // namespace uavbench
