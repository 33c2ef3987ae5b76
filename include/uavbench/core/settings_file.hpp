#pragma once

#include <string>
#include <utility>
#include <vector>

namespace uavbench {

// key=value pairs in the order given (--set, --config files), before they
// are applied to a component's uavbench::Settings.
using SettingList = std::vector<std::pair<std::string, std::string>>;

// Reads a flat YAML mapping of scalars (`learning_rate: 1e-3`) in file
// order. Throws InputError naming the file and the reason.
SettingList read_settings_yaml(const std::string& file);

}  // namespace uavbench
