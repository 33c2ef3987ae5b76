#pragma once

// Other programs this one runs and reads (sbatch, squeue, gnuplot).

#include <string>
#include <vector>

namespace uavbench {

struct CommandOutput {
  int exit_code = 0;  // 127: the program was not found; 128 + N: killed by signal N
  std::string out;    // its stdout
  std::string err;    // its stderr
};

// Runs argv[0] (looked up on PATH) with argv and no shell, stdin from
// /dev/null, and waits for it, reading both of its outputs.
CommandOutput run_command(const std::vector<std::string>& argv);

// `text` as one word for /bin/sh, in single quotes.
std::string shell_quoted(const std::string& text);

}  // namespace uavbench
