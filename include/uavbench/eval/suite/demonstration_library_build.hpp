#pragma once

// Building a demonstration library (`uavbench demos`,
// docs/demonstration-library.md): query i of the library is
// library_query(scene, seed, i), answered by the teacher with seeds of its
// own, replayed and written as its own entry. Entries depend on (seed, i)
// alone, never on --jobs or on an interruption, so a killed run continued
// with `resume` gives the library an uninterrupted one gives (to the
// teacher's own determinism: a planner stopped by the clock finds what
// the machine's speed lets it find).

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

namespace uavbench::eval {

struct LibraryBuildOptions {
  std::string scene;            // built-in name or YAML file (randomised)
  std::string teacher;          // DemonstrationTeacher's spec
  int count = 0;                // entries 0 .. count - 1
  std::uint64_t seed = 0;
  std::filesystem::path out;    // the library's directory
  int jobs = 1;                 // worker processes; 1 plans in this process
  bool resume = false;          // continue the library in `out`
  bool retry_failed = false;    // with resume: plan again the entries that are not clean
  std::ostream* progress = nullptr;  // a line per finished entry (ETA); null: silent
};

struct LibraryBuildSummary {
  int count = 0;             // entries the library asks for
  int entries = 0;           // entries present at the end
  int clean = 0;             // of which clean
  int planned_now = 0;       // entries this run planned (the rest were there)
  double teacher_s = 0.0;    // planning time of every present entry, summed
  double wall_s = 0.0;       // this run's wall time
};

// Checks everything first (scene, teacher, count, jobs, the directory and,
// on resume, that its manifest is of the same scene, teacher and seed), so
// that bad input is refused with one InputError before anything is
// written; then plans the missing entries and rewrites entries.csv.
// A larger count on resume extends the library (its first entries stay);
// a count below an entry already there is refused. With retry_failed the
// entries that are not clean are removed first and planned again (a
// clock-bound teacher on a loaded machine finds less than on an idle one).
LibraryBuildSummary build_demonstration_library(const LibraryBuildOptions& options);

// Largest count (entry files are named by six digits).
inline constexpr int kMaxLibraryCount = 999999;
inline constexpr int kMaxLibraryJobs = 256;

}  // namespace uavbench::eval
