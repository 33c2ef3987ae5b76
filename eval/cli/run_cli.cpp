// The dispatcher of `uavbench`: one subcommand per file, parsed here and run
// here (see README.md).
#include "uavbench/eval/cli/run_cli.hpp"

#include <exception>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/version.hpp"

int uavbench::run_cli(int argc, char** argv) {
  using namespace uavbench::cli;
  CLI::App app{"uavbench: planners and learners on the same UAV scene, the same collision checker, the same scoring"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("uavbench ") + uavbench::kVersion);

  Action action;
  // In the order of a user's work: the scene, the methods, the evaluation.
  add_scenes_command(app, action);
  add_scene_command(app, action);
  add_queries_command(app, action);
  add_rollout_command(app, action);
  add_train_command(app, action);
  add_agents_command(app, action);
  add_plan_command(app, action);
  add_planners_command(app, action);
  add_plan_bench_command(app, action);
  add_demos_command(app, action);
  add_eval_command(app, action);
  add_suite_command(app, action);
  add_suite_cell_command(app, action);
  add_report_command(app, action);

  // Every argument reaches JSON files (run.json records them), and JSON is UTF-8.
  for (int i = 1; i < argc; ++i) {
    if (!uavbench::is_valid_utf8(argv[i])) {
      print_error("argument " + std::to_string(i) + " is not valid UTF-8 (file and directory names are recorded in JSON)");
      return 2;
    }
  }
  // CLI11 would call an unknown command a missing one.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* command : app.get_subcommands({})) {
      known = known || command->get_name() == argv[1];
      if (command->get_description().empty()) continue;  // hidden: suite-cell
      names += (names.empty() ? "" : ", ") + command->get_name();
    }
    if (!known) {
      print_error(std::string("unknown command '") + argv[1] + "' (commands: " + names + "; see --help)");
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(e.what() + std::string(" (see --help)"));
    return 2;
  }
  try {
    return action ? action() : 0;
  } catch (const uavbench::InputError& e) {
    print_error(e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the file system refuses (a symlink loop, a
    // name too long): their input, not our bug.
    print_error(e.path1().string() + ": " + e.code().message());
    return 2;
  } catch (const std::exception& e) {
    print_error(std::string("internal error: ") + e.what());
    return 3;
  }
}

void uavbench::cli::print_error(const std::string& message) {
  std::cerr << "uavbench: error: " << message << '\n';
}
