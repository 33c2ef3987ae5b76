#pragma once

#include <vector>

#include "uavbench/core/registry.hpp"
#include "uavbench/rl/agent.hpp"

namespace uavbench {

// The agents' table (rl/agent_registry.cpp); see core/registry.hpp.
template <>
struct RegistryTraits<rl::Agent> {
  static constexpr const char* kind = "agent";
  static std::vector<Registry<rl::Agent>::Entry> builtins();
};

namespace rl {
using AgentRegistry = Registry<Agent>;
using AgentRegistration = Registration<Agent>;
}  // namespace rl

}  // namespace uavbench
