#pragma once

#include <cstdlib>
#include <string>

#include <sys/wait.h>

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

}  // namespace uavbench::testing
