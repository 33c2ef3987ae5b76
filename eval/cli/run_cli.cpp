// The dispatcher of `uavbench`: one subcommand per file, parsed here and run
// here (see README.md).
#include "uavbench/eval/cli/run_cli.hpp"

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "uavbench/core/error.hpp"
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
  add_rollout_command(app, action);
  add_train_command(app, action);
  add_plan_command(app, action);
  add_planners_command(app, action);
  add_plan_bench_command(app, action);
  add_eval_command(app, action);
  add_suite_command(app, action);
  add_report_command(app, action);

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
  } catch (const std::exception& e) {
    print_error(std::string("internal error: ") + e.what());
    return 3;
  }
}

void uavbench::cli::print_error(const std::string& message) {
  std::cerr << "uavbench: error: " << message << '\n';
}
