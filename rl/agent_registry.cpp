#include "uavbench/rl/agent_registry.hpp"

#include "uavbench/core/error.hpp"
#include "uavbench/rl/ddpg.hpp"
#include "uavbench/rl/sac.hpp"

namespace uavbench::rl {

namespace {
template <typename AgentType>
std::unique_ptr<Agent> make() {
  return std::make_unique<AgentType>();
}
}  // namespace

std::unique_ptr<Agent> make_td3();  // rl/td3.cpp

const std::vector<AgentEntry>& agent_entries() {
  // To add an agent: write its file (docs/adding-an-agent.md) and add one line here.
  static const std::vector<AgentEntry> entries = {
      {"sac", "soft actor-critic (Haarnoja et al. 2018), twin critics, learned temperature", make<Sac>, {}},
      {"ddpg", "deep deterministic policy gradient (Lillicrap et al. 2016)", make<Ddpg>, {}},
      {"sacher", "SAC + hindsight experience replay, the paper's Algorithm 1", make<Sac>, {{"her", "episode"}}},
      {"ddpg-her", "DDPG + hindsight experience replay (Andrychowicz et al. 2017)", make<Ddpg>, {{"her", "episode"}}},
      {"td3", "TD3 (Fujimoto et al. 2018): twin critics, target smoothing, delayed actor", make_td3, {}},
  };
  return entries;
}

std::vector<std::string> agent_names() {
  std::vector<std::string> names;
  for (const auto& entry : agent_entries()) names.push_back(entry.name);
  return names;
}

const AgentEntry& find_agent(const std::string& name) {
  for (const auto& entry : agent_entries()) {
    if (entry.name == name) return entry;
  }
  std::string known;
  for (const auto& n : agent_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown agent '" + name + "' (known: " + known + ")");
}

}  // namespace uavbench::rl
