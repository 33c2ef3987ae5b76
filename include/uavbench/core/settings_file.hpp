#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace uavbench {

// key=value pairs in the order given (--set, --config files), before they
// are applied to a component's uavbench::Settings.
using Setting = std::pair<std::string, std::string>;
using SettingList = std::vector<Setting>;

// "key=value" (--set, suite files) as {key, value}, split at the first '=';
// std::nullopt when there is none (each caller words its own message).
std::optional<Setting> split_setting(const std::string& assignment);

// Reads a flat YAML mapping of scalars (`learning_rate: 1e-3`) in file
// order. Throws InputError naming the file and the reason.
SettingList read_settings_yaml(const std::string& file);

}  // namespace uavbench
