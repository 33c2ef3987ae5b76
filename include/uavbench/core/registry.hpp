#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "uavbench/core/error.hpp"
#include "uavbench/core/settings_file.hpp"

namespace uavbench {

template <typename Product>
class Registry;

// What a room tells the registry of its products: the word for messages
// ("agent", "planner") and its built-in entries, from the one table of the
// room (rl/agents/agent_registry.cpp, planners/planner_registry.cpp):
//
//   template <> struct RegistryTraits<Planner> {
//     static constexpr const char* kind = "planner";
//     static std::vector<Registry<Planner>::Entry> builtins();
//   };
//
// The built-ins are read by Registry::instance() on first use, so linking
// the room as a static library cannot drop them.
template <typename Product>
struct RegistryTraits;

// What one entry can do, as data (OMPL's PlannerSpecs, base/Planner.h, is
// the model): a room specialises it for its products
// (rl/agents/agent_registry.hpp, planners/planner_registry.hpp) before its
// RegistryTraits, and callers ask it instead of naming kinds of method or
// environment. Empty for a product that states nothing.
template <typename Product>
struct Capabilities {};

// The name -> factory table of one kind of component: the one place that
// lists them, read by the CLI, the suites and the benchmarks alike
// (docs/conventions.md, "One table per kind of method").
template <typename Product>
class Registry {
 public:
  struct Entry {
    std::string name;                                // given once, here
    std::string summary;                             // one line for listings
    std::function<std::unique_ptr<Product>()> make;  // tunables at their defaults
    SettingList defaults = {};                       // applied before the user's (e.g. sacher = sac + her=episode)
    Capabilities<Product> capabilities = {};         // what it can run; the room's defaults unless the entry says
  };

  // Built-ins first, then additions in order.
  static Registry& instance() {
    static Registry registry = [] {
      Registry r;
      for (Entry& entry : RegistryTraits<Product>::builtins()) r.add(std::move(entry));
      return r;
    }();
    return registry;
  }

  // InputError if the name is taken or empty.
  void add(Entry entry) {
    const std::string kind = RegistryTraits<Product>::kind;
    if (entry.name.empty()) throw InputError("cannot register a " + kind + " without a name");
    if (contains(entry.name)) throw InputError(kind + " '" + entry.name + "' is already registered");
    if (!entry.make) throw InputError(kind + " '" + entry.name + "': no factory");
    entries_.push_back(std::move(entry));
  }

  // InputError "unknown agent 'x' (known: a, b)" naming the kind.
  const Entry& find(const std::string& name) const {
    for (const Entry& entry : entries_) {
      if (entry.name == name) return entry;
    }
    std::string known;
    for (const Entry& entry : entries_) known += (known.empty() ? "" : ", ") + entry.name;
    throw InputError("unknown " + std::string(RegistryTraits<Product>::kind) + " '" + name +
                     "' (known: " + (known.empty() ? "none" : known) + ")");
  }

  const std::vector<Entry>& entries() const { return entries_; }

  std::vector<std::string> names() const {
    std::vector<std::string> names;
    for (const Entry& entry : entries_) names.push_back(entry.name);
    return names;
  }

 private:
  Registry() = default;
  bool contains(const std::string& name) const {
    for (const Entry& entry : entries_) {
      if (entry.name == name) return true;
    }
    return false;
  }

  std::vector<Entry> entries_;
};

// A static object of this type in any translation unit of a program adds one
// entry before main(): how code outside the source tree registers a method.
//
//   static const uavbench::PlannerRegistration straight{{"straight", "...", [] { return ...; }}};
template <typename Product>
struct Registration {
  explicit Registration(typename Registry<Product>::Entry entry) { Registry<Product>::instance().add(std::move(entry)); }
};

}  // namespace uavbench
