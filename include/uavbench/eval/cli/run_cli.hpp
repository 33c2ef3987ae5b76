#pragma once

namespace uavbench {

// The whole `uavbench` command line: parses argv, runs the chosen command and
// returns the exit code (0 success, 2 bad input, 3 internal error; `plan`
// adds 4 no solution and 5 invalid problem). Every agent and planner in the
// registries is available, including those a program registers itself
// (rl::AgentRegistration, PlannerRegistration), so a program of
// `int main(int argc, char** argv) { return uavbench::run_cli(argc, argv); }`
// plus its registration file is a full uavbench with its methods: suites run
// their cells by re-executing that same program. uavbench::cli_main holds
// exactly this main() (examples/).
int run_cli(int argc, char** argv);

}  // namespace uavbench
