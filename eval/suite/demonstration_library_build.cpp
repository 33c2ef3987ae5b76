#include "uavbench/eval/suite/demonstration_library_build.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <iostream>
#include <set>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "uavbench/core/directory_lock.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/version.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/eval/queries/demonstration_library.hpp"
#include "uavbench/eval/suite/cell_runner.hpp"
#include "uavbench/eval/suite/demonstration_teacher.hpp"

namespace uavbench::eval {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kLockFile = ".demos.lock";

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string duration_text(double seconds) {
  const long total = std::lround(seconds);
  char text[64];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%ld h %02ld min", total / 3600, (total % 3600) / 60);
  } else {
    std::snprintf(text, sizeof text, "%ld min %02ld s", total / 60, total % 60);
  }
  return text;
}

// Says how far the library is: entries and clean share, the rate of this
// run and when it will be done at that rate.
class ProgressLine {
 public:
  ProgressLine(std::ostream* out, int count, int present_at_start)
      : out_(out), count_(count), present_at_start_(present_at_start), start_(Clock::now()) {}

  void say(int present, int clean) const {
    if (out_ == nullptr) return;
    const int planned = present - present_at_start_;
    const double elapsed = seconds_since(start_);
    const double per_minute = elapsed > 0.0 ? 60.0 * planned / elapsed : 0.0;
    char line[256];
    std::snprintf(line, sizeof line, "uavbench demos: %d/%d entries, %d clean (%.1f%%), %.2f per minute", present, count_, clean,
                  present > 0 ? 100.0 * clean / present : 0.0, per_minute);
    *out_ << line;
    if (planned > 0 && present < count_) *out_ << ", ETA " << duration_text((count_ - present) * elapsed / planned);
    *out_ << std::endl;
  }

 private:
  std::ostream* out_;
  int count_;
  int present_at_start_;
  Clock::time_point start_;
};

struct Checked {
  Scene scene;
  LibraryManifest manifest;
  std::vector<int> present;  // entries there, less the failed ones to plan again
  std::vector<int> retried;  // failed entries to plan again
};

// Everything that can be refused, before anything is written.
Checked check_options(const LibraryBuildOptions& options, const DemonstrationTeacher& teacher) {
  if (options.count < 1 || options.count > kMaxLibraryCount) {
    throw InputError("--count " + std::to_string(options.count) + ": must be from 1 to " + std::to_string(kMaxLibraryCount));
  }
  if (options.jobs < 1 || options.jobs > kMaxLibraryJobs) {
    throw InputError("--jobs " + std::to_string(options.jobs) + ": must be from 1 to " + std::to_string(kMaxLibraryJobs));
  }
  if (options.retry_failed && !options.resume) throw InputError("--retry-failed: give --resume too (it plans again the failed entries of a library)");
  Checked checked;
  checked.scene = load_scene(options.scene);
  library_query(checked.scene, options.seed, 0);  // a scene with nothing to draw is refused here
  LibraryManifest& manifest = checked.manifest;
  manifest.scene = checked.scene.name;
  manifest.scene_source = options.scene;
  manifest.teacher = teacher.spec();
  manifest.seed = options.seed;
  manifest.count = options.count;
  manifest.uavbench_version = kVersion;

  const std::string shown = "--out " + options.out.string();
  if (options.out.empty()) throw InputError("--out: empty; give a directory");
  std::error_code ec;
  if (fs::exists(options.out, ec) && !fs::is_directory(options.out, ec)) throw InputError(shown + ": a file is in the way");
  const bool has_manifest = fs::exists(library_manifest_file(options.out), ec);
  // A run killed before its manifest leaves only its lock behind.
  bool is_empty = true;
  if (fs::is_directory(options.out, ec)) {
    for (const auto& file : fs::directory_iterator(options.out)) is_empty = is_empty && file.path().filename() == kLockFile;
  }
  if (!options.resume && has_manifest) throw InputError(shown + ": already holds a library; give --resume to continue it, or another --out");
  if (!has_manifest && !is_empty) throw InputError(shown + ": not empty and not a library; give a new or empty directory");
  if (!has_manifest) return checked;

  const LibraryManifest found = read_library_manifest(options.out);
  const auto differs = [&](const std::string& what, const std::string& there, const std::string& asked) {
    if (there != asked) throw InputError(shown + ": a library of " + what + " " + there + ", not " + asked + " (--resume continues the same library)");
  };
  differs("scene", found.scene, manifest.scene);
  differs("teacher", found.teacher, manifest.teacher);
  differs("seed", std::to_string(found.seed), std::to_string(manifest.seed));
  checked.present = library_entry_indices(options.out);
  if (!checked.present.empty() && checked.present.back() >= options.count) {
    throw InputError("--count " + std::to_string(options.count) + ": the library already holds entry " +
                     std::to_string(checked.present.back()) + "; give at least " + std::to_string(checked.present.back() + 1));
  }
  if (!checked.present.empty()) {
    const int first = checked.present.front();
    const std::string file = library_entry_file(options.out, first).string();
    check_library_query(parse_library_entries_csv(read_file(file), file).front(), checked.scene, options.seed, file);
  }
  if (options.retry_failed) {
    checked.present.clear();
    for (const LibraryEntry& entry : read_library_entries(options.out)) {
      (entry.clean ? checked.present : checked.retried).push_back(entry.index);
    }
  }
  return checked;
}

// Plans `indices` one after the other in this process.
void plan_entries(const Checked& checked, const DemonstrationTeacher& teacher, const fs::path& out, const std::vector<int>& indices,
                  const std::function<void(const LibraryEntry&)>& done) {
  for (int index : indices) {
    const auto start = Clock::now();
    const Query query = library_query(checked.scene, checked.manifest.seed, index);
    TeacherAnswer answer = teacher.answer(checked.scene, query, library_query_seed(checked.manifest.seed, index), out);
    answer.entry.wall_s = seconds_since(start);
    write_library_entry(out, answer.entry, answer.path);
    if (done) done(answer.entry);
  }
}

// Plans `indices` in `jobs` worker processes (worker w takes every jobs-th
// one from the w-th), each with planners of its own; this process watches
// the entry files appear. Throws when a worker failed.
void plan_entries_in_workers(const Checked& checked, const DemonstrationTeacher& teacher, const fs::path& out,
                             const std::vector<int>& indices, int jobs, const std::function<void(int, int)>& seen) {
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  std::vector<pid_t> workers;
  for (int w = 0; w < jobs; ++w) {
    std::vector<int> mine;
    for (std::size_t k = static_cast<std::size_t>(w); k < indices.size(); k += static_cast<std::size_t>(jobs)) mine.push_back(indices[k]);
    const pid_t pid = fork();
    if (pid < 0) throw InputError("cannot start a worker process");
    if (pid == 0) {
      die_with_parent(parent);
      int code = 0;
      try {
        plan_entries(checked, teacher, out, mine, nullptr);
      } catch (const std::exception& e) {
        std::cerr << "uavbench: error: demos worker " << w << ": " << e.what() << std::endl;
        code = 1;
      }
      _exit(code);
    }
    workers.push_back(pid);
  }
  std::set<int> known(checked.present.begin(), checked.present.end());
  int clean = 0;
  for (const LibraryEntry& entry : read_library_entries(out)) clean += entry.clean ? 1 : 0;
  int failed = 0;
  for (std::size_t running = workers.size(); running > 0;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    int status = 0;
    for (pid_t pid; (pid = waitpid(-1, &status, WNOHANG)) > 0;) {
      --running;
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
    }
    const std::size_t before = known.size();
    for (int index : library_entry_indices(out)) {
      if (!known.insert(index).second) continue;
      const std::string file = library_entry_file(out, index).string();
      clean += parse_library_entries_csv(read_file(file), file).front().clean ? 1 : 0;
    }
    if (known.size() != before) seen(static_cast<int>(known.size()), clean);
  }
  if (failed > 0) {
    throw std::runtime_error(std::to_string(failed) + " of " + std::to_string(jobs) +
                             " demos workers failed (their error is above); --resume continues");
  }
}

// A killed writer leaves its temporary beside the file it was writing
// (FileBatch: NAME.tmp.PID); under the lock no other writer is left.
void remove_temporaries(const fs::path& out) {
  for (const char* folder : {"entries", "paths"}) {
    std::error_code ec;
    if (!fs::is_directory(out / folder, ec)) continue;
    for (const auto& file : fs::directory_iterator(out / folder)) {
      if (file.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(file.path(), ec);
    }
  }
}

}  // namespace

LibraryBuildSummary build_demonstration_library(const LibraryBuildOptions& options) {
  const auto start = Clock::now();
  const DemonstrationTeacher teacher(options.teacher);
  Checked checked = check_options(options, teacher);
  create_output_directory(options.out.string(), "--out");
  const DirectoryLock lock(options.out.string(), kLockFile, "--out " + options.out.string(), "uavbench demos");
  remove_temporaries(options.out);
  // A failed entry to plan again is removed first: were this run killed,
  // it is simply missing, and the next resume plans it.
  for (int index : checked.retried) fs::remove(library_entry_file(options.out, index));
  write_file_atomically(library_manifest_file(options.out).string(), library_manifest_text(checked.manifest));

  std::vector<int> todo;
  std::set<int> present(checked.present.begin(), checked.present.end());
  for (int index = 0; index < options.count; ++index) {
    if (!present.count(index)) todo.push_back(index);
  }
  if (options.progress) {
    *options.progress << "uavbench demos: scene " << checked.scene.name << ", teacher " << teacher.spec() << ", seed " << options.seed
                      << ", " << options.count << " entries (" << checked.present.size() << " there, " << todo.size()
                      << " to plan" << (checked.retried.empty() ? "" : ", " + std::to_string(checked.retried.size()) + " of them again")
                      << "), " << options.jobs << (options.jobs == 1 ? " job" : " jobs") << ", out " << options.out.string()
                      << std::endl;
  }
  const ProgressLine progress(options.progress, options.count, static_cast<int>(checked.present.size()));
  if (options.jobs == 1 || todo.size() < 2) {
    int entries = static_cast<int>(checked.present.size());
    int clean = 0;
    for (const LibraryEntry& entry : read_library_entries(options.out)) clean += entry.clean ? 1 : 0;
    plan_entries(checked, teacher, options.out, todo, [&](const LibraryEntry& entry) {
      clean += entry.clean ? 1 : 0;
      progress.say(++entries, clean);
    });
  } else {
    plan_entries_in_workers(checked, teacher, options.out, todo, std::min<int>(options.jobs, static_cast<int>(todo.size())),
                            [&](int entries, int clean) { progress.say(entries, clean); });
  }

  const std::vector<LibraryEntry> entries = read_library_entries(options.out);
  write_file_atomically(library_entries_file(options.out).string(), library_entries_csv(entries));
  LibraryBuildSummary summary;
  summary.count = options.count;
  summary.entries = static_cast<int>(entries.size());
  for (const LibraryEntry& entry : entries) {
    summary.clean += entry.clean ? 1 : 0;
    summary.teacher_s += entry.planning_time_s;
  }
  summary.planned_now = static_cast<int>(todo.size());
  summary.wall_s = seconds_since(start);
  return summary;
}

}  // namespace uavbench::eval
