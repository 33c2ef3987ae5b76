#pragma once

#include <string>

#include "uavbench/env/scene.hpp"

namespace uavbench::python {

// A built-in name or a scene YAML file, as `--scene` reads it; a file that
// is not there is FileNotFoundError with the CLI's message.
Scene load_scene_argument(const std::string& name_or_path);

}  // namespace uavbench::python
