#include "uavbench/core/settings.hpp"

#include <charconv>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/core/settings_file.hpp"

namespace uavbench {

namespace {

// Built by appending: GCC 12 warns falsely (-Wrestrict, bug 105329) on
// "literal" + std::string chains.
std::string interval(const std::string& lo, const std::string& hi) {
  std::string text = "[";
  text.append(lo).append(", ").append(hi).append("]");
  return text;
}

}  // namespace

void Settings::add(Entry entry) {
  const std::string name = entry.name;
  entries_[name] = std::move(entry);
}

void Settings::declare(const std::string& name, double* target, const std::string& help, double lo, double hi) {
  const std::string range = interval(format_double(lo), format_double(hi));
  add({name, help, range, [target] { return format_double(*target); },
       [target, lo, hi, name, range](const std::string& text) {
         double value = 0.0;
         if (!parse_finite_double(text, &value)) throw InputError("expected a finite number, got '" + text + "'");
         if (value < lo || value > hi) throw InputError(text + " is outside " + range);
         *target = value;
       }});
}

void Settings::declare(const std::string& name, int* target, const std::string& help, int lo, int hi) {
  const std::string range = interval(std::to_string(lo), std::to_string(hi));
  add({name, help, range, [target] { return std::to_string(*target); },
       [target, lo, hi, range](const std::string& text) {
         int value = 0;
         const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
         if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
           throw InputError("expected an integer, got '" + text + "'");
         }
         if (value < lo || value > hi) throw InputError(text + " is outside " + range);
         *target = value;
       }});
}

void Settings::declare(const std::string& name, bool* target, const std::string& help) {
  add({name, help, "true|false", [target] { return std::string(*target ? "true" : "false"); },
       [target](const std::string& text) {
         if (text != "true" && text != "false") throw InputError("expected true or false, got '" + text + "'");
         *target = text == "true";
       }});
}

void Settings::declare(const std::string& name, std::string* target, const std::string& help,
                       const std::vector<std::string>& choices) {
  std::string range;
  for (const std::string& c : choices) range += (range.empty() ? "" : "|") + c;
  add({name, help, range, [target] { return *target; },
       [target, choices, range](const std::string& text) {
         for (const std::string& c : choices) {
           if (c == text) {
             *target = text;
             return;
           }
         }
         throw InputError("expected one of " + range + ", got '" + text + "'");
       }});
}

void Settings::declare_text(const std::string& name, std::string* target, const std::string& help) {
  add({name, help, "text", [target] { return *target; }, [target](const std::string& text) { *target = text; }});
}

void Settings::set(const std::string& name, const std::string& value, const std::string& owner) {
  const std::string who = owner.empty() ? "" : owner + ": ";
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& [key, entry] : entries_) known += (known.empty() ? "" : ", ") + key;
    throw InputError(who + "unknown setting '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
  }
  try {
    it->second.set(value);
    set_names_.insert(name);
  } catch (const InputError& e) {
    throw InputError(who + "setting '" + name + "': " + e.what());
  }
}

void Settings::assign(const std::string& assignment, const std::string& owner) {
  const std::optional<Setting> setting = split_setting(assignment);
  if (!setting || setting->first.empty()) {
    throw InputError((owner.empty() ? "" : owner + ": ") + "expected key=value, got '" + assignment + "'");
  }
  set(setting->first, setting->second, owner);
}

std::string Settings::get(const std::string& name) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw InputError("unknown setting '" + name + "'");
  return it->second.get();
}

std::vector<std::pair<std::string, std::string>> Settings::values() const {
  std::vector<std::pair<std::string, std::string>> result;
  for (const auto& [name, entry] : entries_) result.emplace_back(name, entry.get());
  return result;
}

}  // namespace uavbench
