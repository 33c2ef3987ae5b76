#pragma once

// What a suite's learner entry learns from and falls back on
// (docs/suites.md, docs/generalisation.md): its `demonstrations:` and its
// `fallback:`, each checked when the suite is read, so that a bad planner
// spec fails once, not in every cell.

#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "uavbench/core/yaml_reader.hpp"

namespace uavbench {

// A file named in the suite, as the cells see it: absolute, relative to the suite file.
std::string suite_relative_path(const YamlReader& r, const std::string& file);

// `demonstrations:` of the learner at `field`, running on `scenes`: the
// specs with their files and libraries made absolute.
std::vector<std::string> read_learner_demonstrations(const YamlReader& r, const YAML::Node& node, const std::string& field,
                                                     const std::vector<std::string>& scenes);

// `fallback: TEACHER` of the learner at `field`: a teacher spec as `eval
// --fallback` takes it (a planner or a chain A+B), which answers the
// queries its flights do not land clean; refused on a scene without a
// query file (`queries` of the suite), where it would be silently unused.
std::string read_learner_fallback(const YamlReader& r, const YAML::Node& node, const std::string& field,
                                  const std::vector<std::string>& scenes, const std::map<std::string, std::vector<std::string>>& queries);

}  // namespace uavbench
