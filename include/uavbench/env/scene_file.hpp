#pragma once

#include <string>
#include <vector>

#include "uavbench/env/scene.hpp"

namespace uavbench {

// Names of the scenes shipped in env/scenes/ (compiled into the program).
std::vector<std::string> builtin_scene_names();

// A built-in name ("env2") or a path to a YAML file. Throws InputError naming
// the file, the field and the reason for anything it cannot accept.
Scene load_scene(const std::string& name_or_path);

// Parses scene YAML; `origin` names the source in error messages.
Scene parse_scene_yaml(const std::string& yaml_text, const std::string& origin);

// Checks the physical sense of a scene (positive speeds, obstacles clear of
// the start and the landing square, ...). Throws InputError.
void validate_scene(const Scene& scene, const std::string& origin);

// The distance from a cylinder's axis to the nearest start or landing
// square the scene can draw, less the vehicle's body radius: validate_scene
// refuses a cylinder whose radius reaches it.
double cylinder_room(const Scene& scene, const Cylinder& cylinder);

// YAML that parse_scene_yaml reads back to the same scene, bit for bit.
std::string scene_to_yaml(const Scene& scene);

}  // namespace uavbench
