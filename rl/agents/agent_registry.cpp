#include "uavbench/rl/agents/agent_registry.hpp"

#include <algorithm>

#include "uavbench/rl/agents/ddpg.hpp"
#include "uavbench/rl/agents/sac.hpp"

namespace uavbench {

namespace rl {
namespace {
template <typename AgentType>
std::unique_ptr<Agent> make() {
  return std::make_unique<AgentType>();
}
}  // namespace

std::unique_ptr<Agent> make_td3();  // rl/agents/td3.cpp
}  // namespace rl

bool Capabilities<rl::Agent>::runs(rl::EnvironmentKind kind) const {
  return std::find(environment_kinds.begin(), environment_kinds.end(), kind) != environment_kinds.end();
}

std::vector<rl::AgentRegistry::Entry> RegistryTraits<rl::Agent>::builtins() {
  using namespace rl;
  // Hindsight relabelling needs goals to relabel: on a task without them
  // the agent would train as its base agent under another name.
  const AgentCapabilities relabels_goals{goal_conditioned_environment_kinds()};
  // To add an agent: write its file (docs/adding-an-agent.md) and add one line here.
  return {
      {"sac", "soft actor-critic (Haarnoja et al. 2018), twin critics, learned temperature", make<Sac>, {}},
      {"ddpg", "deep deterministic policy gradient (Lillicrap et al. 2016)", make<Ddpg>, {}},
      {"sacher", "SAC + hindsight experience replay, the paper's Algorithm 1", make<Sac>, {{"her", "episode"}},
       relabels_goals},
      {"ddpg-her", "DDPG + hindsight experience replay (Andrychowicz et al. 2017)", make<Ddpg>, {{"her", "episode"}},
       relabels_goals},
      {"td3", "TD3 (Fujimoto et al. 2018): twin critics, target smoothing, delayed actor", make_td3, {}},
  };
}

}  // namespace uavbench
