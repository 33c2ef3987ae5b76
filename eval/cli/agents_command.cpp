// `uavbench agents`: the registered agents (rl/agents/agent_registry.hpp), built in
// or added by the program's own registration files (examples/custom-agent),
// with what each can run.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"

namespace uavbench::cli {

namespace {

struct AgentsOptions {
  bool settings = false;  // also list every agent's settings
};

int run_agents(const AgentsOptions& options) {
  for (const rl::AgentRegistry::Entry& entry : rl::AgentRegistry::instance().entries()) {
    std::cout << entry.name << "  " << entry.summary << "  (runs "
              << rl::environment_kinds_in_words(entry.capabilities.environment_kinds) << ")\n";
    if (!options.settings) continue;
    // The entry's own defaults are training settings too (sacher: her=episode).
    for (const auto& [key, value] : entry.defaults) std::cout << "    " << key << " = " << value << "  (this entry's default)\n";
    const std::unique_ptr<rl::Agent> agent = entry.make();
    for (const auto& [key, setting] : agent->settings().entries()) {
      std::cout << "    " << key << " = " << setting.get() << "  " << setting.range << "  " << setting.help << '\n';
    }
  }
  return 0;
}

}  // namespace

std::string registered_agent_names() {
  std::string names;
  for (const std::string& name : rl::AgentRegistry::instance().names()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

void add_agents_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<AgentsOptions>();
  CLI::App* command = app.add_subcommand("agents", "List the registered agents and the environments each can run");
  command->add_flag("--settings", options->settings, "Also list each agent's settings: value, range, meaning");
  command->callback([&action, options] { action = [options] { return run_agents(*options); }; });
}

}  // namespace uavbench::cli
