#pragma once

#include <vector>

#include "uavbench/core/registry.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"

namespace uavbench {

// What an agent can run, stated in its entry (core/registry.hpp): every
// agent here acts in a continuous action space, which every kind of
// environment has, so what tells them apart is the kinds. An agent that
// relabels goals (HER) needs an environment with goals.
template <>
struct Capabilities<rl::Agent> {
  std::vector<rl::EnvironmentKind> environment_kinds = rl::environment_kinds();

  bool runs(rl::EnvironmentKind kind) const;
};

// The agents' table (rl/agents/agent_registry.cpp); see core/registry.hpp.
template <>
struct RegistryTraits<rl::Agent> {
  static constexpr const char* kind = "agent";
  static std::vector<Registry<rl::Agent>::Entry> builtins();
};

namespace rl {
using AgentRegistry = Registry<Agent>;
using AgentRegistration = Registration<Agent>;
using AgentCapabilities = Capabilities<Agent>;
}  // namespace rl

}  // namespace uavbench
