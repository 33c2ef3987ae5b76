#include "uavbench/core/yaml_reader.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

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

// Records where each document of a stream starts, and nothing else.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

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
  YAML::Node root;
  DocumentStarts documents;
  try {
    root = YAML::Load(text);
    // YAML::Load reads the first document and drops the rest without a
    // word: look for a second one. (Not YAML::LoadAll: on a stray ',' its
    // parser starts a document without moving, forever.)
    std::istringstream in(text);
    YAML::Parser parser(in);
    if (parser.HandleNextDocument(documents)) parser.HandleNextDocument(documents);
  } catch (const YAML::Exception& e) {
    throw InputError(origin_ + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (documents.starts.size() > 1) {
    const YAML::Mark& second = documents.starts[1];
    if (second.pos == documents.starts[0].pos) {
      throw InputError(origin_ + ":" + std::to_string(second.line + 1) +
                       ": not valid YAML: the parser cannot read past this point (a stray ',' or the like)");
    }
    throw InputError(origin_ + ":" + std::to_string(second.line + 1) +
                     ": a second YAML document begins here; the file must hold one (remove the '---' or '...' "
                     "and what follows, or merge it into the first)");
  }
  return root;
}

}  // namespace uavbench
