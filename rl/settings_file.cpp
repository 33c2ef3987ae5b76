#include "uavbench/rl/settings_file.hpp"

#include <yaml-cpp/yaml.h>

#include "uavbench/env/error.hpp"
#include "uavbench/env/io.hpp"

namespace uavbench::rl {

SettingList read_settings_yaml(const std::string& file) {
  const std::string text = read_file(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": not valid YAML (" + e.msg + ", line " + std::to_string(e.mark.line + 1) + ")");
  }
  SettingList settings;
  if (root.IsNull()) return settings;
  if (!root.IsMap()) throw InputError(file + ": expected a mapping of parameter: value");
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (!item.second.IsScalar()) throw InputError(file + ": parameter '" + key + "' must have a single value");
    settings.emplace_back(key, item.second.as<std::string>());
  }
  return settings;
}

}  // namespace uavbench::rl
