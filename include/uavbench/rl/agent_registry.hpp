#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "uavbench/rl/agent.hpp"
#include "uavbench/core/settings_file.hpp"

namespace uavbench::rl {

// One row of the agent table: the one place that lists the agents, read by
// the CLI, the suites and the benchmarks alike (STYLE.md).
struct AgentEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Agent>()> make;  // tunables at their defaults, not yet set up
  // Settings applied before the user's: e.g. SACHER is SAC with the
  // training loop's HER relabelling switched on ("her=episode").
  SettingList defaults;
};

const std::vector<AgentEntry>& agent_entries();
std::vector<std::string> agent_names();
// Throws InputError listing the known names.
const AgentEntry& find_agent(const std::string& name);

}  // namespace uavbench::rl
