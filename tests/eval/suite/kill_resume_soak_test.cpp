// Kill-and-resume soak (issue 15): SIGKILL a training run and a two-job
// suite at random moments, many times, resume each time, and compare the
// end result with an uninterrupted run, bit for bit except the wall-clock
// columns; no process of a killed suite may be left running.
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;
using testing::TempDir;

using testing::group_ends;

// A CSV file with its wall-clock column removed (the only column a resumed
// run may differ in).
std::string without_wall_clock(const fs::path& file) {
  const CsvTable table = CsvTable::read(file.string());
  std::string text;
  const bool has_wall = table.has_column("wall_s");
  for (std::size_t row = 0; row < table.rows(); ++row) {
    for (const char* column : {"episode", "steps", "return", "success", "collided", "random_start"}) {
      if (!table.has_column(column)) continue;
      text += format_double(table.number(row, column)) + ",";
    }
    text += "\n";
  }
  EXPECT_TRUE(has_wall) << file;
  return text;
}

// Every output of a training directory that must not depend on kills.
void expect_same_training(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(without_wall_clock(a / "curve.csv"), without_wall_clock(b / "curve.csv")) << b;
  for (const char* file : {"evals.csv", "losses.csv", "path.csv", "policy.bin", "best.bin"}) {
    EXPECT_EQ(read_file((a / file).string(), std::size_t{1} << 30), read_file((b / file).string(), std::size_t{1} << 30))
        << b / file;
  }
  const auto run_a = nlohmann::json::parse(read_file((a / "run.json").string()));
  const auto run_b = nlohmann::json::parse(read_file((b / "run.json").string()));
  EXPECT_EQ(run_b["status"], "complete");
  EXPECT_EQ(run_a["results"], run_b["results"]) << b;
}

// Kill moments are drawn for this many attempts; the attempt after them runs
// to its end. Bounding the windows instead (by a fraction of an uninterrupted
// run) made the test fail on a loaded machine, where every attempt could be
// killed before it got past the previous one's checkpoint.
constexpr int kKilledAttempts = 15;

// Waits until `state` has been written `count` more times (the run below
// checkpoints every episode), or the process group `pid` has ended: false
// then. Kills timed by the run's own progress, not by the clock, so that
// every attempt gets past a checkpoint and none finishes the run early,
// however loaded the machine is while the reference or an attempt runs.
bool wait_for_checkpoints(const fs::path& state, int count, pid_t pid) {
  std::error_code error;
  fs::file_time_type last = fs::last_write_time(state, error);
  bool exists = !error;
  for (int seen = 0; seen < count;) {
    if (group_ends(pid, 0.0)) return false;
    usleep(1000);
    const fs::file_time_type now = fs::last_write_time(state, error);
    if (error || (exists && now == last)) continue;  // absent, being renamed, or not rewritten yet
    last = now;
    exists = true;
    ++seen;
  }
  return true;
}

const char* const kTraining =
    "--agent sacher --scene env1 --episodes 30 --seed 3 --set hidden_units=16 --set batch_size=32 "
    "--set warmup_steps=300 --set eval_every=5 --set checkpoint_every=1 --set progress_every=1000";

TEST(KillResumeSoakTest, ATrainingRunKilledAtRandomMomentsEndsBitForBitAsAnUninterruptedOne) {
  TempDir dir;
  const fs::path reference = dir.file("reference");
  const auto began = std::chrono::steady_clock::now();
  ASSERT_EQ(run_cli(std::string("train ") + kTraining + " --out " + reference.string()).exit_code, 0);
  // An episode's time, roughly: the kill lands anywhere within one after
  // the attempt's last counted checkpoint.
  const int episode_us = static_cast<int>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - began).count() /
      30);  // kTraining's episodes

  const fs::path killed = dir.file("killed");
  std::mt19937 moments(15);  // the same moments every run of the test
  int kills = 0;
  for (int attempt = 0; attempt <= kKilledAttempts; ++attempt) {
    // Resume when there is a checkpoint; a run killed before its first one starts over.
    const bool resume = fs::exists(killed / "training_state.bin");
    const std::string arguments =
        resume ? "train --resume " + killed.string() : std::string("train ") + kTraining + " --out " + killed.string();
    const pid_t pid = testing::start_cli_in_own_group(arguments, dir.file("log"));
    ASSERT_GT(pid, 0);
    if (attempt < kKilledAttempts) {
      const int checkpoints = std::uniform_int_distribution<int>(1, 3)(moments);
      const int within_us = std::uniform_int_distribution<int>(0, episode_us)(moments);
      if (wait_for_checkpoints(killed / "training_state.bin", checkpoints, pid)) {
        usleep(within_us);
        if (!group_ends(pid, 0.0)) {
          kill(-pid, SIGKILL);
          ++kills;
        }
      }
    }
    ASSERT_TRUE(group_ends(pid, attempt < kKilledAttempts ? 30.0 : 600.0)) << read_file(dir.file("log"));
    if (fs::exists(killed / "run.json") &&
        nlohmann::json::parse(read_file((killed / "run.json").string())).value("status", "") == "complete") {
      break;
    }
  }
  EXPECT_GE(kills, 3) << "the run finished before it was killed often enough to test anything";
  expect_same_training(reference, killed);
}

const char* const kSuite = R"(name: soak
scenes: [env1]
seeds: [1, 2]
learners:
  - {agent: sacher, episodes: 20, set: {hidden_units: 16, batch_size: 32, warmup_steps: 300, eval_every: 5, checkpoint_every: 1}}
)";

TEST(KillResumeSoakTest, ATwoJobSuiteKilledAtRandomMomentsEndsAsAnUninterruptedOneAndLeavesNoProcess) {
  TempDir dir;
  const std::string suite = dir.write("suite.yaml", kSuite);
  const auto began = std::chrono::steady_clock::now();
  ASSERT_EQ(run_cli("suite " + suite + " --out " + dir.file("reference") + " --jobs 2 --no-report").exit_code, 0);
  const int whole_us = static_cast<int>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - began).count());

  const fs::path out = dir.file("killed");
  std::mt19937 moments(16);
  int kills = 0;
  bool finished = false;
  for (int attempt = 0; attempt <= kKilledAttempts && !finished; ++attempt) {
    const std::string resume = fs::exists(out / "cells") ? " --resume" : "";
    const pid_t pid = testing::start_cli_in_own_group(
        "suite " + suite + " --out " + out.string() + " --jobs 2 --no-report --quiet" + resume, dir.file("log"));
    ASSERT_GT(pid, 0);
    if (attempt < kKilledAttempts) {
      usleep(std::uniform_int_distribution<int>(whole_us / 40, whole_us / 4)(moments));
      if (!group_ends(pid, 0.0)) {
        kill(pid, SIGKILL);  // the suite alone, as `kill -9 PID` does: its workers must follow
        ++kills;
      }
      ASSERT_TRUE(group_ends(pid, 60.0)) << "workers or trainers of the killed suite are still running";
    } else {
      ASSERT_TRUE(group_ends(pid, 600.0)) << read_file(dir.file("log"));
    }
    finished = true;
    for (const char* seed : {"seed-1", "seed-2"}) {
      finished = finished && fs::exists(out / "cells/sacher/env1" / seed / "cell.json");
    }
  }
  ASSERT_TRUE(finished) << read_file(dir.file("log"));
  EXPECT_GE(kills, 3);
  for (const char* seed : {"seed-1", "seed-2"}) {
    const fs::path cell = fs::path("cells/sacher/env1") / seed;
    expect_same_training(fs::path(dir.file("reference")) / cell / "train", out / cell / "train");
    auto summary_a = nlohmann::json::parse(read_file((fs::path(dir.file("reference")) / cell / "eval/summary.json").string()));
    auto summary_b = nlohmann::json::parse(read_file((out / cell / "eval/summary.json").string()));
    summary_a.erase("track_wall_s");
    summary_b.erase("track_wall_s");
    EXPECT_EQ(summary_a, summary_b) << cell;
  }
}

}  // namespace
}  // namespace uavbench
