#pragma once

// Reading a cell file's JSON fields the way every record of cell_files.hpp
// does (private to core: cell_files.cpp, cell_scores.cpp).

#include <limits>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "uavbench/core/cell_files.hpp"

namespace uavbench::cell_json {

using nlohmann::json;

// A measured number: missing -> NaN (not measured); null -> `if_null`
// (writers put null where the value was not finite).
inline double number(const json& j, const char* key, double if_null = kNotMeasured) {
  if (!j.contains(key)) return kNotMeasured;
  if (j[key].is_null()) return if_null;
  return j[key].get<double>();
}

// Clearances and distances: null stands for +infinity.
inline double distance(const json& j, const char* key) { return number(j, key, std::numeric_limits<double>::infinity()); }

template <typename T>
std::optional<T> optional_field(const json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<T>();
}

// Settings as text; a value of another type (hand-edited files) as its JSON.
inline std::map<std::string, std::string> text_map(const json& j, const char* key) {
  std::map<std::string, std::string> map;
  if (!j.contains(key) || !j[key].is_object()) return map;
  for (const auto& [name, value] : j[key].items()) map[name] = value.is_string() ? value.get<std::string>() : value.dump();
  return map;
}


// A flag renamed to the outputs' vocabulary: `key`, else its older name.
inline bool renamed_flag(const json& j, const char* key, const char* older) {
  if (j.contains(key)) return j.at(key).get<bool>();
  return j.value(older, false);
}

}  // namespace uavbench::cell_json
