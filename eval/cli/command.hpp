#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace uavbench::cli {

// A subcommand registers its flags on `app` and, when chosen, stores the work
// to do in `action`; main() runs it after parsing. Each command lives in its
// own file as an options struct plus a run…(const Options&) function, so
// the dispatcher only parses (STYLE.md).
using Action = std::function<int()>;

void add_scenes_command(CLI::App& app, Action& action);
void add_scene_command(CLI::App& app, Action& action);
void add_rollout_command(CLI::App& app, Action& action);
void add_train_command(CLI::App& app, Action& action);
void add_plan_command(CLI::App& app, Action& action);
void add_planners_command(CLI::App& app, Action& action);
void add_plan_bench_command(CLI::App& app, Action& action);
void add_eval_command(CLI::App& app, Action& action);
void add_suite_command(CLI::App& app, Action& action);
void add_report_command(CLI::App& app, Action& action);

// Prints "uavbench: error: <message>" on stderr: one line, for bad input.
void print_error(const std::string& message);

}  // namespace uavbench::cli
