#include "uavbench/core/settings_file.hpp"

#include <set>

#include <yaml-cpp/yaml.h>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/yaml_reader.hpp"

namespace uavbench {

std::optional<Setting> split_setting(const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) return std::nullopt;
  return Setting{assignment.substr(0, equals), assignment.substr(equals + 1)};
}

SettingList read_settings_yaml(const std::string& file) {
  const std::string text = read_file(file);
  const YAML::Node root = YamlReader(file).load(text);
  SettingList settings;
  std::set<std::string> seen;
  if (root.IsNull()) return settings;
  if (!root.IsMap()) throw InputError(file + ": expected a mapping of parameter: value");
  for (const auto& item : root) {
    const std::string key = YamlReader(file).key(item.first, "");
    if (!item.second.IsScalar()) throw InputError(file + ": parameter '" + key + "' must have a single value");
    if (!seen.insert(key).second) throw InputError(file + ": parameter '" + key + "' is given twice");
    settings.emplace_back(key, item.second.Scalar());
  }
  return settings;
}

}  // namespace uavbench
