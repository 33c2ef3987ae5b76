#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench::testing {

// What running the built `uavbench` program printed and returned.
struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

// Runs `uavbench ARGUMENTS` as a user would, with no standard input. The
// program is the one ctest names in UAVBENCH_CLI (the build's own).
inline CliRun run_cli(const std::string& arguments) {
  const char* cli = std::getenv("UAVBENCH_CLI");
  const std::string program = cli ? cli : UAVBENCH_BINARY_DIR "/uavbench";
  TempDir logs;
  const std::string command =
      program + " " + arguments + " > " + logs.file("out") + " 2> " + logs.file("err") + " < /dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(logs.file("out")), read_file(logs.file("err"))};
}

// Starts `uavbench ARGUMENTS` in the background, in a process group of its
// own (so that what it leaves running can be found and killed), with stdout
// and stderr to `log`; returns its pid (also the group's id), or -1.
inline int start_cli_in_own_group(const std::string& arguments, const std::string& log) {
  const char* cli = std::getenv("UAVBENCH_CLI");
  const std::string program = cli ? cli : UAVBENCH_BINARY_DIR "/uavbench";
  const std::string command = "setsid " + program + " " + arguments + " > " + log + " 2>&1 & echo $!";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  int pid = -1;
  if (std::fscanf(pipe, "%d", &pid) != 1) pid = -1;
  pclose(pipe);
  return pid;
}

// Whether any process of group `group`, or the group's leader itself, is
// still running. The leader counts on its own because just after
// start_cli_in_own_group returns it may not have called setsid() yet, and its
// group would look empty. Zombies do not count: a process started by
// start_cli_in_own_group is reparented to PID 1, which may reap it late, and
// kill(-group, 0) would still find it.
inline bool group_running(int group) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream in(entry.path() / "stat");
    std::string stat;
    if (!in || !std::getline(in, stat)) continue;
    // pid (comm) state ppid pgrp ...: the comm may hold spaces, so read after ')'.
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    int pid = 0;
    std::istringstream(stat.substr(0, close)) >> pid;
    std::istringstream fields(stat.substr(close + 1));
    char state = 0;
    int ppid = 0, pgrp = 0;
    if (fields >> state >> ppid >> pgrp && (pgrp == group || pid == group) && state != 'Z' && state != 'X') return true;
  }
  return false;
}

// Waits up to `seconds` for group `group` to have no running process.
inline bool group_ends(int group, double seconds) {
  for (int i = 0; i <= static_cast<int>(seconds * 20); ++i) {
    if (!group_running(group)) return true;
    if (seconds > 0.0) usleep(50000);
  }
  return false;
}

inline int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Bad input: exit 2, nothing on stdout, one line on stderr that says `expected`.
inline void expect_one_line_error(const CliRun& r, const std::string& expected) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("uavbench: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
}

}  // namespace uavbench::testing
