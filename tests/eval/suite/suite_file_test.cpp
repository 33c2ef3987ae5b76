#include "uavbench/eval/suite/suite_file.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "support/mujoco.hpp"
#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"

namespace uavbench {
namespace {

using testing::TempDir;

const std::string kSuite = R"(name: t
scenes: [env1, env2]
seeds: [3, 4, 5]
learners:
  - {agent: sacher, episodes: 10, set: {batch_size: 32}}
  - {agent: sac, label: sac-long, episodes: 20}
planners:
  - {planner: ompl-sst, time_limit: 0.5}
)";

std::string load_error(const std::string& yaml) {
  TempDir dir;
  const std::string file = dir.write("suite.yaml", yaml);
  try {
    load_suite(file);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(SuiteFileTest, AMethodWithSeedsOfItsOwnRunsOnThoseOnly) {
  TempDir dir;
  const SuiteSpec spec =
      load_suite(dir.write("suite.yaml", replace(kSuite, "time_limit: 0.5}", "time_limit: 0.5, seeds: [4]}")));
  EXPECT_EQ(spec.methods[2].seeds, std::vector<std::uint64_t>{4});
  const std::vector<SuiteCell> cells = suite_cells(spec);
  ASSERT_EQ(cells.size(), 2u * 2u * 3u + 2u);  // the learners on every seed, the planner on seed 4 of each scene
  int planner_cells = 0;
  for (const SuiteCell& cell : cells) {
    if (cell.method->label != "ompl-sst") continue;
    ++planner_cells;
    EXPECT_EQ(cell.seed, 4u) << cell.dir;
  }
  EXPECT_EQ(planner_cells, 2);
  EXPECT_NE(load_error(replace(kSuite, "time_limit: 0.5}", "time_limit: 0.5, seeds: [9]}"))
                .find("planners[0].seeds': seed 9 is not one of the suite's seeds"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "episodes: 20}", "episodes: 20, seeds: [3, 3]}")).find("learners[1].seeds[1]"),
            std::string::npos);
}

TEST(SuiteFileTest, ALearnersConfigFileGivesItsSettingsAndSetWinsOverIt) {
  TempDir dir;
  dir.write("recipe.yaml", "# a recipe\nbatch_size: 64\ngamma: 0.95\n");
  const SuiteSpec spec = load_suite(
      dir.write("suite.yaml", replace(kSuite, "set: {batch_size: 32}}", "config: recipe.yaml, set: {batch_size: 32}}")));
  // In order: the file's, then set's; the last of a key is the one applied.
  EXPECT_EQ(spec.methods[0].settings, (std::vector<std::string>{"batch_size=64", "gamma=0.95", "batch_size=32"}));
  EXPECT_NE(load_error(replace(kSuite, "set: {batch_size: 32}}", "config: none.yaml}")).find("learners[0].config"),
            std::string::npos);
  dir.write("bad.yaml", "no_such_setting: 1\n");
  EXPECT_NE(load_error(replace(kSuite, "set: {batch_size: 32}}", "config: " + dir.file("bad.yaml") + "}"))
                .find("no_such_setting"),
            std::string::npos);
}

TEST(SuiteFileTest, EveryMethodSceneAndSeedIsACell) {
  TempDir dir;
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", kSuite));
  ASSERT_EQ(spec.methods.size(), 3u);
  EXPECT_EQ(spec.methods[0].settings, std::vector<std::string>{"batch_size=32"});
  EXPECT_EQ(spec.methods[1].label, "sac-long");
  EXPECT_EQ(spec.methods[2].time_limit_s, 0.5);
  const std::vector<SuiteCell> cells = suite_cells(spec);
  ASSERT_EQ(cells.size(), 3u * 2u * 3u);
  EXPECT_EQ(cells.front().dir, "cells/sacher/env1/seed-3");
  // Every method on a scene and seed before the next seed, every seed before the next scene.
  EXPECT_EQ(cells[1].dir, "cells/sac-long/env1/seed-3");
  EXPECT_EQ(cells[3].dir, "cells/sacher/env1/seed-4");
  EXPECT_EQ(cells[9].dir, "cells/sacher/env2/seed-3");
  EXPECT_EQ(cells.back().dir, "cells/ompl-sst/env2/seed-5");
}

TEST(SuiteFileTest, SceneFilesAreFoundBesideTheSuite) {
  TempDir dir;
  dir.write("walls.yaml", "name: walls\n");
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", replace(kSuite, "env2]", "walls.yaml]")));
  EXPECT_EQ(resolve_suite_scene(spec, "walls.yaml"), dir.file("walls.yaml"));
  EXPECT_EQ(suite_cells(spec).back().dir, "cells/ompl-sst/walls/seed-5");
}

TEST(SuiteFileTest, BadSuitesAreRefusedWithFieldAndReason) {
  EXPECT_NE(load_error(kSuite + "budget: 3\n").find("'budget': unknown field"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "name: t\n", "")).find("'name': missing"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "seeds: [3, 4, 5]", "seeds: []")).find("'seeds'"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "seeds: [3, 4, 5]", "seeds: [-1]")).find("'seeds[0]'"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "env2]", "env9]")).find("not a built-in scene"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "episodes: 10,", "episodes: 0,")).find("'learners[0].episodes': must be > 0"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "episodes: 10,", "episodes: 2.5,")).find("whole number"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "agent: sacher", "agent: sachr")).find("unknown agent 'sachr'"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "planner: ompl-sst", "planner: astar")).find("unknown planner 'astar'"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "label: sac-long", "label: sacher")).find("used twice"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "label: sac-long", "label: 'a/b'")).find("may use only"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "time_limit: 0.5", "time_limit: .nan")).find("finite number"),
            std::string::npos);
  EXPECT_NE(load_error("name: t\nscenes: [env1]\nseeds: [1]\n").find("at least one learner or planner"),
            std::string::npos);
  EXPECT_NE(load_error("{").find("not valid YAML"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "time_limit: 0.5", "time_limit: 1e10")).find("'planners[0].time_limit': at most"),
            std::string::npos);
  // Settings are checked against the agent or planner before any cell runs.
  EXPECT_NE(load_error(replace(kSuite, "batch_size: 32", "batch_sise: 32")).find("'learners[0].set': unknown setting 'batch_sise'"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "batch_size: 32", "batch_size: 0")).find("'learners[0].set'"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "batch_size: 32", "batch_size: 32, batch_size: 64")).find("'learners[0].set.batch_size': given twice"),
            std::string::npos);
  EXPECT_NE(load_error(kSuite + "name: again\n").find("'name': given twice"), std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "time_limit: 0.5}", "time_limit: 0.5, set: {goal_bias: 7}}")).find("'planners[0].set'"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "time_limit: 0.5}", "time_limit: 0.5, set: {bogus: 1}}")).find("unknown setting 'bogus'"),
            std::string::npos);
}

// A suite beside the UAV scenes may list MuJoCo tasks (docs/suites.md,
// "MuJoCo tasks"): learners train there for steps, planners have no cells.
const std::string kMixedSuite = R"(name: m
scenes: [env1, mujoco:hopper, mujoco:ant-velocity]
seeds: [1, 2]
learners:
  - {agent: sac, episodes: 10, steps: 600}
  - {agent: td3, steps: 1e6, scenes: [mujoco:hopper], set: {eval_every_steps: 200}}
planners:
  - {planner: nlopt-slsqp, time_limit: 1}
)";

TEST(SuiteFileTest, PlannersHaveNoCellsOnMujocoTasksAndLearnersTrainThereForSteps) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  TempDir dir;
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", kMixedSuite));
  EXPECT_EQ(spec.methods[0].episodes, 10);
  EXPECT_EQ(spec.methods[0].steps, 600u);
  EXPECT_EQ(spec.methods[1].steps, 1000000u);
  EXPECT_EQ(spec.methods[1].episodes, 0);
  EXPECT_EQ(spec.methods[1].scenes, std::vector<std::string>{"mujoco:hopper"});
  const std::vector<SuiteCell> cells = suite_cells(spec);
  // sac on 3 scenes, td3 on one, the planner on env1 only; 2 seeds each.
  ASSERT_EQ(cells.size(), (3u + 1u + 1u) * 2u);
  std::vector<std::string> dirs;
  for (const SuiteCell& cell : cells) dirs.push_back(cell.dir);
  EXPECT_EQ(dirs[0], "cells/sac/env1/seed-1");
  EXPECT_EQ(dirs[1], "cells/nlopt-slsqp/env1/seed-1");
  EXPECT_EQ(dirs[4], "cells/sac/mujoco-hopper/seed-1");
  EXPECT_EQ(dirs[5], "cells/td3/mujoco-hopper/seed-1");
  EXPECT_EQ(dirs.back(), "cells/sac/mujoco-ant-velocity/seed-2");
  for (const SuiteCell& cell : cells) {
    if (cell.method->kind == SuiteMethod::Kind::kPlanner) {
      EXPECT_EQ(cell.scene, "env1") << cell.dir;
    }
  }
  // A MuJoCo task is the trainer's name, not a file beside the suite.
  EXPECT_EQ(resolve_suite_scene(spec, "mujoco:hopper"), "mujoco:hopper");
  EXPECT_EQ(suite_scene_key("mujoco:ant-velocity"), "mujoco-ant-velocity");
}

TEST(SuiteFileTest, BadMujocoEntriesAreRefusedWithTheirField) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  // A learner's budget is required on the kind of scene it meets, and refused on the other.
  EXPECT_NE(load_error(replace(kMixedSuite, "episodes: 10, steps: 600", "episodes: 10"))
                .find("'learners[0].steps': missing: the learner runs on the MuJoCo scene mujoco:hopper"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kMixedSuite, "episodes: 10, steps: 600", "steps: 600"))
                .find("'learners[0].episodes': missing: the learner runs on the UAV scene env1"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kMixedSuite, "steps: 1e6,", "episodes: 5, steps: 1e6,")).find("'learners[1].episodes': the learner runs on MuJoCo scenes only"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "episodes: 10,", "episodes: 10, steps: 600,")).find("'learners[0].steps': the learner runs on UAV scenes only"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kMixedSuite, "steps: 600", "steps: 2.5")).find("'learners[0].steps': expected a whole number"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kMixedSuite, "steps: 600", "steps: 0")).find("'learners[0].steps': must be > 0"),
            std::string::npos);
  // Demonstrations and queries are UAV things.
  EXPECT_NE(load_error(replace(kMixedSuite, "steps: 600}", "steps: 600, demonstrations: [planner:nlopt-slsqp]}"))
                .find("'learners[0].demonstrations': demonstrations are paths of a UAV scene, and the learner also runs on mujoco:hopper"),
            std::string::npos);
  EXPECT_NE(load_error(kMixedSuite + "queries:\n  mujoco:hopper: q.csv\n").find("'queries.mujoco:hopper': a MuJoCo task has no start and goal"),
            std::string::npos);
  // Planners cannot run MuJoCo tasks.
  EXPECT_NE(load_error(replace(kMixedSuite, "time_limit: 1}", "time_limit: 1, scenes: [mujoco:hopper]}"))
                .find("'planners[0].scenes': a planner cannot run the MuJoCo task mujoco:hopper"),
            std::string::npos);
  EXPECT_NE(load_error(replace(replace(kMixedSuite, "env1, ", ""), "episodes: 10, ", "")).find("'planners[0]': the suite's scenes are all MuJoCo tasks"),
            std::string::npos);
  // Tasks, and the scenes a method names, are checked.
  EXPECT_NE(load_error(replace(kMixedSuite, "mujoco:ant-velocity", "mujoco:humanoid")).find("'scenes[2]': scene 'mujoco:humanoid': no such MuJoCo task"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kMixedSuite, "scenes: [mujoco:hopper]", "scenes: [mujoco:walker2d]"))
                .find("'learners[1].scenes[0]': 'mujoco:walker2d' is not one of the suite's scenes"),
            std::string::npos);
  // Settings are checked against the loop of each kind of scene the learner meets.
  EXPECT_NE(load_error(replace(kMixedSuite, "eval_every_steps: 200", "eval_every: 20")).find("'learners[1].set': unknown setting 'eval_every'"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kMixedSuite, "steps: 600}", "steps: 600, set: {eval_every_steps: 200}}"))
                .find("'learners[0].set': on the UAV scenes: unknown setting 'eval_every_steps'"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kMixedSuite, "steps: 600}", "steps: 600, set: {checkpoint_every: 5}}"))
                .find("'learners[0].set': on the MuJoCo scenes: unknown setting 'checkpoint_every'"),
            std::string::npos);
}

// What a method can run is its registry entry's to say (docs/suites.md,
// "What a method can run"): an agent added with kinds of its own is refused
// the others, with the field and the kinds it runs.
const rl::AgentRegistration kUavOnlyAgent{{"uav-only-sac", "SAC, registered by this test for UAV scenes only",
                                           [] { return rl::AgentRegistry::instance().find("sac").make(); },
                                           {},
                                           rl::AgentCapabilities{{rl::EnvironmentKind::kUavScene}}}};

TEST(SuiteFileTest, AnAgentIsRefusedTheKindsItsEntryLeavesOut) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  const std::string uav_only = replace(kMixedSuite, "{agent: sac, episodes: 10, steps: 600}", "{agent: uav-only-sac, episodes: 10}");
  EXPECT_NE(load_error(uav_only).find("'learners[0]': agent 'uav-only-sac' cannot run the MuJoCo task mujoco:hopper "
                                      "(it runs UAV scenes); give it 'scenes:' without it"),
            std::string::npos)
      << load_error(uav_only);
  EXPECT_NE(load_error(replace(uav_only, "episodes: 10}", "episodes: 10, scenes: [env1, mujoco:ant-velocity]}"))
                .find("'learners[0].scenes[1]': agent 'uav-only-sac' cannot run the MuJoCo velocity-goal task mujoco:ant-velocity"),
            std::string::npos);
  // On the scenes it runs, it is a learner like any other.
  TempDir dir;
  const SuiteSpec spec = load_suite(dir.write("suite.yaml", replace(uav_only, "episodes: 10}", "episodes: 10, scenes: [env1]}")));
  EXPECT_EQ(spec.methods[0].episodes, 10);
  EXPECT_EQ(spec.methods[0].steps, 0u);
}

TEST(SuiteFileTest, AnAgentThatRelabelsGoalsIsRefusedATaskWithoutGoals) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  // sacher's HER needs goals: the velocity-goal task has them, the plain task not.
  const std::string sacher = replace(kMixedSuite, "{agent: td3, steps: 1e6, scenes: [mujoco:hopper]", "{agent: sacher, steps: 1e6, scenes: [mujoco:hopper]");
  EXPECT_NE(load_error(sacher).find("'learners[1].scenes[0]': agent 'sacher' cannot run the MuJoCo task mujoco:hopper "
                                    "(it runs UAV scenes and MuJoCo velocity-goal tasks)"),
            std::string::npos)
      << load_error(sacher);
  TempDir dir;
  EXPECT_EQ(load_suite(dir.write("suite.yaml", replace(sacher, "[mujoco:hopper]", "[mujoco:ant-velocity]"))).methods[1].steps, 1000000u);
}

// suites/mujoco.yaml (not run by the tests: 20 cells of 0.8-1.8 h each).
TEST(SuiteFileTest, TheMujocoSuiteIsTwentyLearnerCellsOfAMillionSteps) {
  UAVBENCH_SKIP_WITHOUT_MUJOCO();
  const SuiteSpec spec = load_suite(UAVBENCH_SOURCE_DIR "/suites/mujoco.yaml");
  const std::vector<SuiteCell> cells = suite_cells(spec);
  EXPECT_EQ(cells.size(), 3u * 4u + 2u * 4u);
  for (const SuiteCell& cell : cells) {
    EXPECT_EQ(cell.scene.rfind("mujoco:", 0), 0u) << cell.dir;
    EXPECT_EQ(cell.method->steps, 1000000u) << cell.dir;
    // SAC on all eight, TD3 and DDPG on the standard tasks, SACHER on the velocity goals.
    const bool velocity = cell.scene.ends_with("-velocity");
    if (cell.method->name == "sacher") {
      EXPECT_TRUE(velocity) << cell.dir;
    }
    if (cell.method->name == "td3" || cell.method->name == "ddpg") {
      EXPECT_FALSE(velocity) << cell.dir;
    }
    EXPECT_TRUE(cell.method->settings.empty()) << cell.dir;  // the loop's evaluation defaults
  }
}

// Every suite the project ships loads: a typo in one would only show when
// someone starts a run of hours.
TEST(SuiteFileTest, EveryShippedSuiteLoads) {
  int suites = 0;
  for (const auto& entry : std::filesystem::directory_iterator(UAVBENCH_SOURCE_DIR "/suites")) {
    if (entry.path().extension() != ".yaml") continue;
    // A build without MuJoCo refuses the MuJoCo suite, saying so.
    if (!rl::have_mujoco() && entry.path().filename() == "mujoco.yaml") {
      try {
        load_suite(entry.path().string());
        ADD_FAILURE() << entry.path() << " loads without MuJoCo";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("built without MuJoCo"), std::string::npos) << e.what();
      }
      ++suites;
      continue;
    }
    EXPECT_NO_THROW({
      const SuiteSpec spec = load_suite(entry.path().string());
      EXPECT_FALSE(suite_cells(spec).empty()) << entry.path();
    }) << entry.path();
    ++suites;
  }
  EXPECT_GE(suites, 5);
}

// Cell directories are named from labels, scene files and seeds: none of
// them may lead out of cells/ or put two cells in one directory.
TEST(SuiteFileTest, CellDirectoriesCannotEscapeOrCollide) {
  EXPECT_NE(load_error(replace(kSuite, "label: sac-long", "label: '..'")).find("'learners[1].label': label '..' must not"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "label: sac-long", "label: .hidden")).find("must not be empty or begin with '.'"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "seeds: [3, 4, 5]", "seeds: [3, 4, 3]")).find("'seeds[2]': seed 3 is listed twice"),
            std::string::npos);
  EXPECT_NE(load_error(replace(kSuite, "env2]", "env1]")).find("'scenes[1]'"), std::string::npos);

  TempDir dir;
  std::filesystem::create_directories(dir.file("a"));
  std::filesystem::create_directories(dir.file("b"));
  dir.write("a/walls.yaml", "name: walls\n");
  dir.write("b/walls.yaml", "name: other walls\n");
  dir.write("env2.yaml", "name: not the built-in\n");
  auto error_of = [&](const std::string& scenes) {
    try {
      load_suite(dir.write("suite.yaml", replace(kSuite, "scenes: [env1, env2]", scenes)));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("scenes: [a/walls.yaml, b/walls.yaml]").find("would share the cell directory 'walls'"),
            std::string::npos);
  EXPECT_NE(error_of("scenes: [env2, env2.yaml]").find("would share the cell directory 'env2'"), std::string::npos);
  EXPECT_EQ(error_of("scenes: [env2, a/walls.yaml]"), "");
}

}  // namespace
}  // namespace uavbench
