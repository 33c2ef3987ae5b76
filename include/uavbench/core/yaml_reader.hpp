#pragma once

#include <initializer_list>
#include <string>

#include <yaml-cpp/yaml.h>

#include "uavbench/core/range.hpp"

namespace uavbench {

// Strict reading of one YAML file, shared by every file format of the
// project (scenes, suites, vehicles): every field has a known name and type,
// and every error is an InputError of one line naming the file, the field
// and the reason: "FILE: field 'kinematics.dt': must be > 0, got 0".
class YamlReader {
 public:
  explicit YamlReader(std::string origin) : origin_(std::move(origin)) {}

  const std::string& origin() const { return origin_; }
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const;

  // `node` is a mapping whose keys are all in `known`.
  void expect_map(const YAML::Node& node, const std::string& field, std::initializer_list<const char*> known) const;

  double number(const YAML::Node& node, const std::string& field) const;  // finite
  double positive(const YAML::Node& node, const std::string& field) const;
  int positive_integer(const YAML::Node& node, const std::string& field) const;
  // A number (fixed value) or [lo, hi] with lo <= hi.
  Range range(const YAML::Node& node, const std::string& field) const;
  bool boolean(const YAML::Node& node, const std::string& field) const;
  std::string text(const YAML::Node& node, const std::string& field) const;  // non-empty
  // A mapping's key as text: a key that is a list or a mapping (`[1, 2]: x`,
  // which YAML allows) is refused, not converted.
  std::string key(const YAML::Node& key, const std::string& parent) const;

  // "parent.key", or "key" at the top level.
  static std::string qualified(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

  // Parses `text`, which must hold one YAML document; a syntax error or a
  // second document is an InputError with the line number.
  YAML::Node load(const std::string& text) const;

 private:
  std::string origin_;
};

}  // namespace uavbench
