// uavbench: planning versus learning on UAV navigation (see README.md). The
// program is the command line and nothing else; built twice, as the
// `uavbench` executable and as uavbench::cli_main, the main() of programs
// outside the tree that register methods of their own (examples/).
#include "uavbench/eval/cli/run_cli.hpp"

int main(int argc, char** argv) { return uavbench::run_cli(argc, argv); }
