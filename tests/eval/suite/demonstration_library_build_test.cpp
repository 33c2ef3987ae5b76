// `uavbench demos`, run as a user runs it: the same seed gives the same
// library, whatever --jobs and however often it is killed and resumed; bad
// input is one line and leaves nothing behind.
#include <csignal>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/queries/demonstration_library.hpp"

namespace uavbench::eval {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

// Deterministic teachers (stopped by a count, not by the clock), so that
// two libraries can be compared entry by entry: RRT stops at its first
// landing path, NLopt after a fixed number of evaluations.
const std::string kTeacher = "ompl-rrt:30+nlopt-slsqp:60:starts=1:max_evaluations=40:refine=false";
const std::string kScene = "env1-random";

std::string demos(const std::string& out, int count, const std::string& extra = "") {
  return "demos --scene " + kScene + " --teacher " + kTeacher + " --count " + std::to_string(count) + " --seed 3 --out " + out +
         " " + extra;
}

// The library without its timing columns (planning and wall times differ
// from run to run; everything else may not).
std::string without_times(const fs::path& dir) {
  std::vector<LibraryEntry> entries = read_library_entries(dir);
  for (LibraryEntry& e : entries) {
    e.planning_time_s = e.first.planning_time_s = e.second.planning_time_s = e.wall_s = 0.0;
  }
  std::string text = library_entries_csv(entries);
  for (const LibraryEntry& e : entries) {
    if (e.clean) text += read_file(library_path_file(dir, e.index).string());
  }
  return text;
}

void expect_same_library(const fs::path& a, const fs::path& b, int count) {
  EXPECT_EQ(read_library_entries(a).size(), static_cast<std::size_t>(count));
  EXPECT_EQ(without_times(a), without_times(b));
  EXPECT_EQ(CsvTable::read(library_entries_file(b).string()).rows(), static_cast<std::size_t>(count));
}

TEST(DemosCommandTest, TheSameSeedGivesTheSameLibraryWithOneJobOrTwo) {
  TempDir dir;
  const CliRun one = run_cli(demos(dir.file("one"), 4, "--jobs 1"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const CliRun two = run_cli(demos(dir.file("two"), 4, "--jobs 2"));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  expect_same_library(dir.file("one"), dir.file("two"), 4);
  const nlohmann::json line = nlohmann::json::parse(one.out);
  EXPECT_EQ(line["entries"], 4);
  EXPECT_NE(one.err.find("4/4 entries"), std::string::npos) << one.err;
  EXPECT_NE(two.err.find("4/4 entries"), std::string::npos) << two.err;
  // Another seed, another library.
  ASSERT_EQ(run_cli("demos --scene " + kScene + " --teacher " + kTeacher + " --count 4 --seed 4 --out " + dir.file("other")).exit_code, 0);
  EXPECT_NE(without_times(dir.file("one")), without_times(dir.file("other")));
  // The manifest says what the library is.
  const LibraryManifest manifest = read_library_manifest(dir.file("one"));
  EXPECT_EQ(manifest.scene, kScene);
  EXPECT_EQ(manifest.teacher, kTeacher);
  EXPECT_EQ(manifest.seed, 3u);
  EXPECT_EQ(manifest.count, 4);
  // Its clean entries come back as (query, path) pairs.
  const std::vector<LibraryDemonstration> clean = read_library_demonstrations(dir.file("one"), load_scene(kScene));
  EXPECT_EQ(static_cast<int>(clean.size()), line["clean"].get<int>());
}

TEST(DemosCommandTest, AKilledRunResumedGivesTheLibraryOfAnUninterruptedOne) {
  TempDir dir;
  const int count = 8;  // three kills of at most two entries each leave some to resume
  ASSERT_EQ(run_cli(demos(dir.file("reference"), count)).exit_code, 0);
  const fs::path killed = dir.file("killed");
  int kills = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const pid_t pid = testing::start_cli_in_own_group(demos(killed.string(), count, "--jobs 2 --resume"), dir.file("log"));
    ASSERT_GT(pid, 0);
    // Kill it once it has written another entry: the whole group, or (as
    // `kill -9 PID` does) the command alone, whose workers must follow.
    const std::size_t before = library_entry_indices(killed).size();
    for (int i = 0; i < 600 && testing::group_running(pid) && library_entry_indices(killed).size() <= before; ++i) usleep(50000);
    if (testing::group_running(pid)) {
      kill(attempt % 2 == 0 ? -pid : pid, SIGKILL);
      ++kills;
    }
    ASSERT_TRUE(testing::group_ends(pid, 30.0)) << "workers of the killed run are still running";
  }
  EXPECT_GE(kills, 2) << "the run finished before it was killed often enough to test anything";
  EXPECT_LT(library_entry_indices(killed).size(), static_cast<std::size_t>(count));
  const CliRun resumed = run_cli(demos(killed.string(), count, "--resume"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_library(dir.file("reference"), killed, count);
  // A larger count extends the library: its first entries stay as they were.
  ASSERT_EQ(run_cli(demos(killed.string(), count + 1, "--resume")).exit_code, 0);
  EXPECT_EQ(read_library_entries(killed).size(), static_cast<std::size_t>(count + 1));
}

TEST(DemosCommandTest, BadInputIsOneLineAndWritesNothing) {
  TempDir dir;
  const std::string out = dir.file("lib");
  const std::string good = "--teacher zero-torque --count 3 --seed 1 --out " + out;
  const std::pair<std::string, std::string> cases[] = {
      {"demos --scene env2 " + good, "no queries to draw"},
      {"demos --scene no-such-scene " + good, "no-such-scene"},
      {"demos --scene env2-random --teacher no-such-planner --count 3 --out " + out, "--teacher no-such-planner"},
      {"demos --scene env2-random --teacher ompl-sst:1+ompl-rrt:1 --count 3 --out " + out, "takes no warm start"},
      {"demos --scene env2-random --teacher zero-torque --count 0 --out " + out, "--count 0"},
      {"demos --scene env2-random --teacher zero-torque --count 3 --jobs 0 --out " + out, "--jobs 0"},
      {"demos --scene env2-random --teacher zero-torque --count 3 --seed -1 --out " + out, "seed"},
      {"demos --scene env2-random --teacher zero-torque --count 3 --retry-failed --out " + out, "give --resume too"},
  };
  for (const auto& [arguments, expected] : cases) {
    testing::expect_one_line_error(run_cli(arguments), expected);
    EXPECT_FALSE(fs::exists(out)) << arguments;
  }
  // A directory that holds something else, or a library without --resume,
  // is refused and left as it was.
  fs::create_directories(out);
  write_file_atomically(dir.file("lib/notes.txt"), "mine\n");
  testing::expect_one_line_error(run_cli("demos --scene env2-random " + good), "not empty and not a library");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
  const std::string library = dir.file("library");
  ASSERT_EQ(run_cli("demos --scene env2-random --teacher zero-torque --count 2 --seed 1 --out " + library).exit_code, 0);
  const std::string entries = read_file(library_entries_file(library).string());
  testing::expect_one_line_error(run_cli("demos --scene env2-random --teacher zero-torque --count 2 --seed 1 --out " + library),
                                 "give --resume");
  // --resume continues the same library only.
  testing::expect_one_line_error(
      run_cli("demos --scene env2-random --teacher zero-torque --count 2 --seed 2 --out " + library + " --resume"), "seed 1, not 2");
  testing::expect_one_line_error(
      run_cli("demos --scene env1-random --teacher zero-torque --count 2 --seed 1 --out " + library + " --resume"), "scene");
  testing::expect_one_line_error(
      run_cli("demos --scene env2-random --teacher ompl-rrt:1 --count 2 --seed 1 --out " + library + " --resume"), "teacher");
  testing::expect_one_line_error(
      run_cli("demos --scene env2-random --teacher zero-torque --count 1 --seed 1 --out " + library + " --resume"), "at least 2");
  EXPECT_EQ(read_file(library_entries_file(library).string()), entries);
  EXPECT_EQ(read_library_manifest(library).count, 2);
  // A run killed before its manifest left only its lock: that directory is
  // still a new one.
  const std::string locked = dir.file("locked");
  fs::create_directories(locked);
  write_file_atomically(dir.file("locked/.demos.lock"), "12345\n");
  EXPECT_EQ(run_cli("demos --scene env2-random --teacher zero-torque --count 1 --seed 1 --out " + locked).exit_code, 0);
  // A scene file changed under the same name draws other queries: resuming is refused.
  std::string yaml = read_file(UAVBENCH_SOURCE_DIR "/env/scenes/env1-random.yaml");
  const std::string scene = dir.write("scene.yaml", yaml);
  const std::string of_file = dir.file("of-file");
  ASSERT_EQ(run_cli("demos --scene " + scene + " --teacher zero-torque --count 1 --seed 1 --out " + of_file).exit_code, 0);
  yaml.replace(yaml.find("goal: {x: [-2, 4]"), 17, "goal: {x: [-2, 3]");
  dir.write("scene.yaml", yaml);
  testing::expect_one_line_error(
      run_cli("demos --scene " + scene + " --teacher zero-torque --count 2 --seed 1 --resume --out " + of_file),
      "is not the one scene 'env1-random' draws for it");
}

TEST(DemosCommandTest, AFailedEntryIsRecordedWithWhyAndHasNoPath) {
  TempDir dir;
  const std::string library = dir.file("library");
  const CliRun run = run_cli("demos --scene env2-random --teacher zero-torque --count 6 --seed 1 --out " + library);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  int failed = 0;
  for (const LibraryEntry& e : read_library_entries(library)) {
    if (e.clean) continue;
    ++failed;
    EXPECT_FALSE(e.message.empty());
    EXPECT_EQ(e.first.planner, "zero-torque");
    EXPECT_FALSE(fs::exists(library_path_file(library, e.index)));
  }
  EXPECT_GT(failed, 0);
  // --retry-failed plans the failed ones again, and only those.
  const std::string before = without_times(library);
  const CliRun retry = run_cli("demos --scene env2-random --teacher zero-torque --count 6 --seed 1 --resume --retry-failed --out " + library);
  ASSERT_EQ(retry.exit_code, 0) << retry.err;
  std::ostringstream said;  // (built by a stream: GCC 12 warns of a false overlap in a chain of string +)
  said << "(" << 6 - failed << " there, " << failed << " to plan, " << failed << " of them again)";
  EXPECT_NE(retry.err.find(said.str()), std::string::npos) << retry.err;
  EXPECT_EQ(without_times(library), before);
}

}  // namespace
}  // namespace uavbench::eval
