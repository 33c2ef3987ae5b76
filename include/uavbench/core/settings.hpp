#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace uavbench {

// Named tunables of a component (an agent, a planner, the vehicle), declared
// once with their default, range and help, and set by string from
// `--set key=value`, config files and suite files, so that no component
// writes flag-parsing code of its own (OMPL's declareParam, in spirit).
//
// A Settings object points into its owner's fields: declare them in the
// owner's constructor and keep the Settings a member of the same owner.
class Settings {
 public:
  struct Entry {
    std::string name;
    std::string help;
    std::string range;  // human-readable, e.g. "[0, 1]" or "sac|ddpg"
    std::function<std::string()> get;
    std::function<void(const std::string&)> set;  // throws InputError
  };

  void declare(const std::string& name, double* target, const std::string& help, double lo, double hi);
  void declare(const std::string& name, int* target, const std::string& help, int lo, int hi);
  void declare(const std::string& name, bool* target, const std::string& help);
  void declare(const std::string& name, std::string* target, const std::string& help,
               const std::vector<std::string>& choices);
  // Free text, e.g. a file name; "" is a valid value (usually "none").
  void declare_text(const std::string& name, std::string* target, const std::string& help);

  // Sets one value; InputError for an unknown name, a malformed value or one
  // out of its range. `owner` names the component in the message.
  void set(const std::string& name, const std::string& value, const std::string& owner = "");
  // "key=value"; InputError when there is no '='.
  void assign(const std::string& assignment, const std::string& owner = "");

  bool has(const std::string& name) const { return entries_.count(name) > 0; }
  // Whether someone set this entry through set() (a registry default, the
  // user's --set, a saved policy's value), so that a component can derive a
  // default it only knows at setup, e.g. from the action size, and still
  // keep a value it was given.
  bool was_set(const std::string& name) const { return set_names_.count(name) > 0; }
  std::string get(const std::string& name) const;
  // All settings in name order, with their current values.
  std::vector<std::pair<std::string, std::string>> values() const;
  const std::map<std::string, Entry>& entries() const { return entries_; }

 private:
  void add(Entry entry);
  std::map<std::string, Entry> entries_;
  std::set<std::string> set_names_;
};

}  // namespace uavbench
