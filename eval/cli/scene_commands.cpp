// `uavbench scenes` and `uavbench scene show SCENE`.
#include <iostream>

#include "command.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench::cli {

namespace {

struct SceneShowOptions {
  std::string scene;  // built-in name or YAML file
};

int run_scenes() {
  for (const std::string& name : builtin_scene_names()) {
    const Scene scene = load_scene(name);
    std::cout << name << "\t" << scene.obstacles.size() << " obstacles, v1 = " << scene.kinematics.v1
              << ", start (" << scene.start.nominal().x << ", " << scene.start.nominal().y << ", "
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
