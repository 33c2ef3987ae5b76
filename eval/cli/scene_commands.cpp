// `uavbench scenes` and `uavbench scene show SCENE`.
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::cli {

namespace {

struct SceneShowOptions {
  std::string scene;  // built-in name or YAML file
};

std::string range_text(const Range& r) {
  std::ostringstream text;
  text.precision(4);
  if (r.is_fixed()) {
    text << r.lo;
  } else {
    text << "[" << r.lo << ", " << r.hi << "]";
  }
  return text.str();
}

int run_scenes() {
  for (const std::string& name : builtin_scene_names()) {
    const Scene scene = load_scene(name);
    std::cout << name << "\t" << scene.obstacles.size() << " obstacles, v1 = " << scene.kinematics.v1;
    if (is_randomised(scene)) {
      // `uavbench queries` draws from these.
      std::cout << ", start x " << range_text(scene.start.x) << ", y " << range_text(scene.start.y) << ", psi "
                << range_text(scene.start.psi) << ", goal x " << range_text(scene.goal.x) << ", y "
                << range_text(scene.goal.y) << " (randomised)\n";
      continue;
    }
    std::cout << ", start (" << scene.start.nominal().x << ", " << scene.start.nominal().y << ", "
              << scene.start.nominal().z << "), goal (" << scene.goal.nominal().x << ", " << scene.goal.nominal().y
              << ")\n";
  }
  return 0;
}

int run_scene_show(const SceneShowOptions& options) {
  std::cout << scene_to_yaml(load_scene(options.scene));
  return 0;
}

}  // namespace

void add_scenes_command(CLI::App& app, Action& action) {
  CLI::App* command = app.add_subcommand("scenes", "List the built-in scenes");
  command->callback([&action] { action = run_scenes; });
}

void add_scene_command(CLI::App& app, Action& action) {
  CLI::App* scene = app.add_subcommand("scene", "Inspect a scene");
  scene->require_subcommand(1);
  auto options = std::make_shared<SceneShowOptions>();
  CLI::App* show = scene->add_subcommand("show", "Print the resolved scene as YAML (it loads back to the same scene)");
  show->add_option("SCENE", options->scene, "Built-in scene name (see `uavbench scenes`) or path to a scene YAML file")
      ->required();
  show->callback([&action, options] { action = [options] { return run_scene_show(*options); }; });
}

}  // namespace uavbench::cli
