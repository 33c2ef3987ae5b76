#pragma once

#include <string>
#include <utility>
#include <vector>

namespace uavbench::detail {

// (name, YAML text) of every file in env/scenes/, embedded at build time.
const std::vector<std::pair<std::string, std::string>>& builtin_scene_texts();

}  // namespace uavbench::detail
