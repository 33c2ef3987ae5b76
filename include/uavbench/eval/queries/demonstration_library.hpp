#pragma once

// A demonstration library (docs/demonstration-library.md): many training
// queries of a randomised scene, each answered by a teacher, replayed, and
// kept when the answer lands clean. This file is its form on disk and its
// reader; `uavbench demos` builds it (eval/suite/demonstration_library_build.hpp)
// and `train --demonstrations library:DIR` reads it.
//
//   DIR/library.json          the manifest: version, scene, teacher, seed, count
//   DIR/entries/NNNNNN.csv    one entry (header + one row): query, outcome, why
//   DIR/paths/NNNNNN.csv      the replayed path of a clean entry (path.csv form)
//   DIR/entries.csv           every entry of DIR/entries/, rewritten at the end of a run
//
// An entry's path file is written before its entry file, each through a
// temporary and a rename: an entry file that exists is whole, and its path
// (when it is clean) is there.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "uavbench/core/cell_files.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene.hpp"

namespace uavbench::eval {

// Raised when the form on disk changes; a reader refuses other versions.
inline constexpr int kDemonstrationLibraryVersion = 1;

struct LibraryManifest {
  int version = kDemonstrationLibraryVersion;
  std::string scene;         // the scene's name
  std::string scene_source;  // --scene as given (built-in name or file)
  std::string teacher;       // --teacher as given
  std::uint64_t seed = 0;
  int count = 0;             // entries asked for: indices 0 .. count - 1
  std::string uavbench_version;
};

// One teacher run inside an entry (the first planner, or the chained one).
struct TeacherStage {
  std::string planner;                 // registry name; "" when the stage did not run
  std::string status;                  // the planner's status, or "error"
  double planning_time_s = kNotMeasured;
  double total_return = kNotMeasured;  // of the replayed answer; NaN without one
  bool clean = false;                  // the replay landed without a collision
};

struct LibraryEntry {
  int index = 0;
  std::uint64_t query_seed = 0;  // library_query_seed(seed, index)
  Query query;
  std::string status;            // the kept (or, failed, the best) answer's planner status
  std::string kept;              // the planner whose answer was kept; "" when none is clean
  double planning_time_s = 0.0;  // every stage's planning time, summed (what the entry cost the teacher)
  double total_return = kNotMeasured;
  bool landed = false;
  bool clean = false;            // landed without a collision: the entry is a demonstration
  bool collided = false;
  int steps = 0;
  double min_clearance = kNotMeasured;  // +infinity without obstacles
  TeacherStage first;
  TeacherStage second;           // planner "" for a one-planner teacher
  std::string message;           // why it failed, in the planners' words ("" when clean)
  double wall_s = 0.0;           // wall time of the whole entry (planning, replays, files)
};

// A clean entry as a learner wants it: the query and its replayed path.
struct LibraryDemonstration {
  Query query;
  Path path;
  int index = 0;                 // the entry's
  double planning_time_s = 0.0;  // what the entry cost the teacher
};

// The seed query `index` of a library with seed `seed` is drawn from:
// draw_queries(scene, 1, library_query_seed(seed, index)) is that query,
// so an entry depends on (seed, index) alone. The top bit is always set,
// so no library query can come from `uavbench queries --seed S` with
// S < 2^63 (every held-out file): see docs/demonstration-library.md.
std::uint64_t library_query_seed(std::uint64_t seed, int index);
Query library_query(const Scene& scene, std::uint64_t seed, int index);

// The entry's query is the one `scene` draws for its index (a scene file
// changed under the same name draws others); InputError naming `origin`.
void check_library_query(const LibraryEntry& entry, const Scene& scene, std::uint64_t seed, const std::string& origin);

std::filesystem::path library_manifest_file(const std::filesystem::path& dir);
std::filesystem::path library_entry_file(const std::filesystem::path& dir, int index);
std::filesystem::path library_path_file(const std::filesystem::path& dir, int index);
std::filesystem::path library_entries_file(const std::filesystem::path& dir);

std::string library_manifest_text(const LibraryManifest& manifest);
// InputError naming the file when it is missing, not a manifest or of another version.
LibraryManifest read_library_manifest(const std::filesystem::path& dir);

// The entries CSV (header, then one row per entry in the given order).
std::string library_entries_csv(const std::vector<LibraryEntry>& entries);
std::vector<LibraryEntry> parse_library_entries_csv(const std::string& text, const std::string& origin);

// Writes `path` (when the entry is clean) and then the entry, each
// atomically, so that an entry file never exists without its path.
void write_library_entry(const std::filesystem::path& dir, const LibraryEntry& entry, const Path& path);

// The indices whose entry file exists (whole, by construction), ascending.
// Temporaries and other names are ignored.
std::vector<int> library_entry_indices(const std::filesystem::path& dir);

// Every entry of DIR/entries/, by index; InputError naming the file when one
// is not an entry of this library (its index or query differ from its name
// and the manifest's seed).
// `below` > 0: only the entries of indices below it (library:DIR:N), the
// others not read at all.
std::vector<LibraryEntry> read_library_entries(const std::filesystem::path& dir, int below = 0);

// The clean entries as (query, path) pairs, by index: what
// `train --demonstrations library:DIR` learns from. Each query is checked
// to be the one `scene` draws for its index, and each path to start at its
// query's start and to be sampled at the scene's dt.
// `below` as for read_library_entries.
std::vector<LibraryDemonstration> read_library_demonstrations(const std::filesystem::path& dir, const Scene& scene,
                                                              int below = 0);

}  // namespace uavbench::eval
