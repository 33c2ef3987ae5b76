#include "uavbench/rl/agents/agent.hpp"

#include <cmath>

namespace uavbench::rl {

bool UpdateLosses::finite() const {
  return std::isfinite(critic) && std::isfinite(actor) && std::isfinite(temperature) && std::isfinite(alpha);
}

}  // namespace uavbench::rl
