#include "uavbench/core/yaml_reader.hpp"

#include <algorithm>
#include <set>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

namespace {

std::string join(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace

void YamlReader::fail(const std::string& field, const std::string& reason) const {
  throw InputError(origin_ + ": field '" + (field.empty() ? std::string("(top level)") : field) + "': " + reason);
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& field,
                            std::initializer_list<const char*> known) const {
  if (!node.IsMap()) fail(field, "expected a mapping of {" + join(known) + "}");
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string key = this->key(entry.first, field);
    // yaml-cpp keeps both and reads the first: a second value would be ignored.
    if (!seen.insert(key).second) fail(qualified(field, key), "given twice");
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      fail(qualified(field, key), "unknown field (expected one of: " + join(known) + ")");
    }
  }
}

std::string YamlReader::key(const YAML::Node& key, const std::string& parent) const {
  if (!key.IsScalar()) fail(parent, "a key that is a list or a mapping (keys are field names)");
  if (!is_valid_utf8(key.Scalar())) fail(parent, "a key that is not valid UTF-8");
  return key.Scalar();
}

double YamlReader::number(const YAML::Node& node, const std::string& field) const {
  if (!node) fail(field, "missing");
  if (!node.IsScalar()) fail(field, "expected a number");
  double value = 0.0;
  if (!parse_finite_double(node.Scalar(), &value)) fail(field, "expected a finite number, got '" + node.Scalar() + "'");
  return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& field) const {
  const double value = number(node, field);
  if (!(value > 0.0)) fail(field, "must be > 0, got " + format_double(value));
  return value;
}

int YamlReader::positive_integer(const YAML::Node& node, const std::string& field) const {
  const double value = positive(node, field);
  if (value != static_cast<double>(static_cast<int>(value))) fail(field, "expected a whole number");
  return static_cast<int>(value);
}

Range YamlReader::range(const YAML::Node& node, const std::string& field) const {
  if (node.IsScalar()) return Range::fixed(number(node, field));
  if (!node.IsSequence() || node.size() != 2) fail(field, "expected a number or a range [lo, hi]");
  const Range r{number(node[0], field + "[0]"), number(node[1], field + "[1]")};
  if (r.lo > r.hi) fail(field, "empty range [" + format_double(r.lo) + ", " + format_double(r.hi) + "]: lo > hi");
  return r;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& field) const {
  if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false")) return node.Scalar() == "true";
  fail(field, "expected true or false");
}

std::string YamlReader::text(const YAML::Node& node, const std::string& field) const {
  if (!node) fail(field, "missing");
  if (!node.IsScalar() || node.Scalar().empty()) fail(field, "expected a non-empty string");
  if (!is_valid_utf8(node.Scalar())) fail(field, "not valid UTF-8");
  return node.Scalar();
}

YAML::Node YamlReader::load(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin_ + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

}  // namespace uavbench
