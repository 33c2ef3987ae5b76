#pragma once

#include <charconv>
#include <cstdint>
#include <functional>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>

namespace uavbench::cli {

// A subcommand registers its flags on `app` and, when chosen, stores the work
// to do in `action`; main() runs it after parsing. Each command lives in its
// own file as an options struct plus a run…(const Options&) function, so
// the dispatcher only parses (docs/conventions.md, "A command is an options
// struct and a run function").
using Action = std::function<int()>;

void add_scenes_command(CLI::App& app, Action& action);
void add_scene_command(CLI::App& app, Action& action);
void add_rollout_command(CLI::App& app, Action& action);
void add_train_command(CLI::App& app, Action& action);
void add_agents_command(CLI::App& app, Action& action);
void add_plan_command(CLI::App& app, Action& action);
void add_planners_command(CLI::App& app, Action& action);
void add_plan_bench_command(CLI::App& app, Action& action);
void add_eval_command(CLI::App& app, Action& action);
void add_suite_command(CLI::App& app, Action& action);
void add_suite_cell_command(CLI::App& app, Action& action);
void add_report_command(CLI::App& app, Action& action);
void add_queries_command(CLI::App& app, Action& action);
void add_demos_command(CLI::App& app, Action& action);

// A --seed: a whole number in [0, 2^64). CLI11 reads "-1" into an unsigned
// as 2^64 - 1 without a word (and clamps what is larger), and its own range
// check prints a 300-digit bound.
inline const CLI::Validator kSeedValidator(
    [](std::string& text) {
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      const bool whole = !text.empty() && error == std::errc() && end == text.data() + text.size();
      return whole ? std::string() : "a seed is a whole number from 0 to 2^64 - 1, not '" + text + "'";
    },
    "SEED");

// The registered agents' names, "sac, ddpg, ...": built in, then those a
// program's registration files added before main() (agents_command.cpp).
std::string registered_agent_names();

// Prints "uavbench: error: <message>" on stderr: one line, for bad input.
void print_error(const std::string& message);

}  // namespace uavbench::cli
