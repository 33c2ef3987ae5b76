// The demonstration library's form on disk and its reader: entries written
// one by one are read back as they were, only whole entries are read, and
// the clean ones come back as (query, path) pairs a learner can fly.
#include "uavbench/eval/queries/demonstration_library.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::eval {
namespace {

using testing::TempDir;

// An entry as `uavbench demos` writes it: the query of the library's seed,
// flown with `torques` and scored by replay.
LibraryEntry flown_entry(const Scene& scene, std::uint64_t seed, int index, const std::vector<double>& torques, Path* path) {
  LibraryEntry entry;
  entry.index = index;
  entry.query_seed = library_query_seed(seed, index);
  entry.query = library_query(scene, seed, index);
  const Flight flight = fly(scene, entry.query.start, entry.query.goal, torques);
  entry.status = "exact";
  entry.landed = flight.success;
  entry.collided = flight.collided;
  entry.clean = flight.success && !flight.collided;
  entry.kept = entry.clean ? "ompl-sst" : "";
  entry.total_return = flight.total_return;
  entry.steps = flight.steps;
  entry.min_clearance = flight.min_clearance;
  entry.planning_time_s = 0.25 * (index + 1);
  entry.first = {"ompl-sst", "exact", 0.25 * (index + 1), flight.total_return, entry.clean};
  entry.message = entry.clean ? "" : "ompl-sst: does not land, says \"no\", twice";
  *path = flight.path;
  return entry;
}

// The paper's straight flight of Environment I with a goal that moves a
// little: zero torque lands clean from every query of this scene.
Scene straight_line_scene(const TempDir& dir, const std::string& goal_range = "[0, 0.05]") {
  return load_scene(dir.write("straight.yaml", R"(name: straight-random
bounds: {x: [-5, 25], y: [-5, 25], z: [0, 10]}
start: {x: 20, y: 20, z: 10, psi: 3.9269908169872414, psi_dot: 0}
goal: {x: )" + goal_range + ", y: " + goal_range + R"(}
landing: {lx: 0.2, ly: 0.2}
kinematics: {v1: 2, v2: 0.5, dt: 0.1, tau: [-0.5, 0.5]}
reward: {k1: 0.001, k2: 0.0001, c1: 10, c2: 10, c3: 0.2}
obstacles: []
)"));
}

void write_manifest(const std::filesystem::path& dir, std::uint64_t seed) {
  LibraryManifest manifest;
  manifest.scene = "straight-random";
  manifest.scene_source = "straight.yaml";
  manifest.teacher = "ompl-sst:1";
  manifest.seed = seed;
  manifest.count = 10;
  std::filesystem::create_directories(dir);
  write_file_atomically(library_manifest_file(dir).string(), library_manifest_text(manifest));
}

TEST(DemonstrationLibraryTest, QueryIDependsOnTheSeedAndIOnlyAndIsNeverAHeldOutFilesQuery) {
  const Scene scene = load_scene("env2-random");
  const Query third = library_query(scene, 1, 3);
  EXPECT_EQ(third.id, 3);
  EXPECT_EQ(third.start, library_query(scene, 1, 3).start);
  EXPECT_NE(third.start, library_query(scene, 2, 3).start);
  EXPECT_NE(third.start, library_query(scene, 1, 4).start);
  // The query is the one `uavbench queries --seed library_query_seed(...)` draws first.
  EXPECT_EQ(third.start, draw_queries(scene, 1, library_query_seed(1, 3)).front().start);
  // Every query seed has its top bit set: a held-out file drawn with a seed
  // below 2^63 (2026 for the committed ones; the library's own seed too)
  // starts from another generator state.
  const std::vector<Query> held_out = draw_queries(scene, 200, 1);
  std::set<double> held_out_x;
  for (const Query& q : held_out) held_out_x.insert(q.start.x);
  for (int i = 0; i < 200; ++i) {
    EXPECT_GE(library_query_seed(1, i), std::uint64_t{1} << 63);
    EXPECT_EQ(held_out_x.count(library_query(scene, 1, i).start.x), 0u) << "library query " << i;
  }
}

TEST(DemonstrationLibraryTest, AnEntryReadsBackAsItWasWritten) {
  TempDir dir;
  const Scene scene = straight_line_scene(dir);
  write_manifest(dir.path(), 7);
  Path clean_path, failed_path;
  const LibraryEntry clean = flown_entry(scene, 7, 0, {}, &clean_path);
  LibraryEntry failed = flown_entry(scene, 7, 1, std::vector<double>(400, 0.5), &failed_path);
  ASSERT_TRUE(clean.clean) << "zero torque flies the straight line into the landing square";
  ASSERT_FALSE(failed.clean) << "full torque circles and never lands";
  write_library_entry(dir.path(), clean, clean_path);
  write_library_entry(dir.path(), failed, failed_path);

  const std::vector<LibraryEntry> read = read_library_entries(dir.path());
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].query, clean.query);
  EXPECT_EQ(read[0].kept, "ompl-sst");
  EXPECT_EQ(read[0].total_return, clean.total_return);
  EXPECT_EQ(read[0].planning_time_s, 0.25);
  EXPECT_EQ(read[1].query_seed, failed.query_seed);
  EXPECT_FALSE(read[1].clean);
  EXPECT_TRUE(read[1].kept.empty());
  // A message with the CSV's separators and quotes stays one field.
  EXPECT_EQ(read[1].message, "ompl-sst: does not land; says 'no'; twice");
  EXPECT_TRUE(read[1].second.planner.empty());
  EXPECT_TRUE(std::isnan(read[1].second.planning_time_s));
  // Only a clean entry has a path file.
  EXPECT_TRUE(std::filesystem::exists(library_path_file(dir.path(), 0)));
  EXPECT_FALSE(std::filesystem::exists(library_path_file(dir.path(), 1)));
}

TEST(DemonstrationLibraryTest, TheReaderReturnsTheCleanEntriesAsQueryAndPathThatReplayToTheirScore) {
  TempDir dir;
  const Scene scene = straight_line_scene(dir);
  write_manifest(dir.path(), 3);
  for (int index : {0, 1, 2}) {
    Path path;
    const std::vector<double> torques = index == 1 ? std::vector<double>(400, 0.5) : std::vector<double>{};
    write_library_entry(dir.path(), flown_entry(scene, 3, index, torques, &path), path);
  }
  const std::vector<LibraryDemonstration> demonstrations = read_library_demonstrations(dir.path(), scene);
  ASSERT_EQ(demonstrations.size(), 2u);
  EXPECT_EQ(demonstrations[0].query.id, 0);
  EXPECT_EQ(demonstrations[1].query.id, 2);
  for (const LibraryDemonstration& d : demonstrations) {
    EXPECT_EQ(d.path.samples.front().state, d.query.start);
    const Flight again = replay(scene_for_query(scene, d.query), d.path);
    EXPECT_TRUE(again.success && !again.collided);
    EXPECT_EQ(again.total_return, fly(scene, d.query.start, d.query.goal, {}).total_return);
  }
  EXPECT_THROW(read_library_demonstrations(dir.path(), load_scene("env1-random")), InputError);
  // The same name with other ranges draws other queries: refused, not mixed.
  EXPECT_THROW(read_library_demonstrations(dir.path(), straight_line_scene(dir, "[0, 0.04]")), InputError);
}

TEST(DemonstrationLibraryTest, TemporariesAndStrayFilesAreNotEntries) {
  TempDir dir;
  const Scene scene = straight_line_scene(dir);
  write_manifest(dir.path(), 3);
  Path path;
  write_library_entry(dir.path(), flown_entry(scene, 3, 0, {}, &path), path);
  // What a writer killed mid-entry leaves: its temporary, half written.
  const std::string whole = read_file(library_entry_file(dir.path(), 0).string());
  std::ofstream(library_entry_file(dir.path(), 1).string() + ".tmp.12345") << whole.substr(0, whole.size() / 2);
  std::ofstream((dir.path() / "entries" / "notes.csv").string()) << "x\n";
  EXPECT_EQ(library_entry_indices(dir.path()), std::vector<int>{0});
  EXPECT_EQ(read_library_entries(dir.path()).size(), 1u);
}

TEST(DemonstrationLibraryTest, AnEntryOfAnotherLibraryOrVersionIsRefusedNamingTheFile) {
  TempDir dir;
  const Scene scene = straight_line_scene(dir);
  write_manifest(dir.path(), 3);
  Path path;
  LibraryEntry entry = flown_entry(scene, 4, 0, {}, &path);  // seed 4's query in seed 3's library
  write_library_entry(dir.path(), entry, path);
  try {
    read_library_entries(dir.path());
    FAIL() << "an entry of another seed was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("000000.csv"), std::string::npos) << e.what();
  }
  write_file_atomically(library_manifest_file(dir.path()).string(), "{\"version\": 99}\n");
  EXPECT_THROW(read_library_manifest(dir.path()), InputError);
  EXPECT_THROW(read_library_manifest(dir.path() / "nowhere"), InputError);
}

}  // namespace
}  // namespace uavbench::eval
