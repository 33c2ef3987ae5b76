#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/core/settings.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"
#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

// What an agent needs to know about its problem; observations already hold
// the goal (the paper merges it into the state) and are normalised by the
// caller; actions are in [-1, 1]^action_size.
struct AgentContext {
  int observation_size = 0;
  int action_size = 0;
  std::uint64_t seed = 0;  // network initialisation and the agent's own noise
};

// Losses of one update, for progress lines, divergence checks and
// losses.csv. An agent leaves the ones it has not got at 0.
struct UpdateLosses {
  double critic = 0.0;
  double actor = 0.0;
  double temperature = 0.0;
  double alpha = 0.0;  // SAC's entropy temperature after the update
  // Of the actor's step, when the update took one (TD3 delays it):
  bool actor_step = false;
  double q = 0.0;       // mean over the batch of the critic's value of the actor's action
  double cloned = 0.0;  // share of the batch's demonstration columns the Q-filter cloned; 0 without
  bool finite() const;
};

// One differentiable loss of an agent and the parameters it differentiates,
// for the registry-wide gradient check (tests/rl/agent_gradient_test.cpp).
struct LossProbe {
  std::string name;
  Vector* parameters = nullptr;                // perturbed in place by the check
  const Vector* gradients = nullptr;           // written by loss(true)
  std::function<double(bool gradients)> loss;  // on the batch given to loss_probes(), noise fixed
};

// An off-policy agent (SB3's small API; one training run drives it on every
// environment behind the interface (environment.hpp): rl/training/training_run.hpp;
// HER lives in the replay side, so agents never see goals).
//
// Lifecycle: the registry creates an agent with its tunables at their
// defaults; the caller may set them by string through settings(); then
// setup() sizes every buffer and initialises the networks from the seed.
// After setup, update() allocates nothing.
class Agent {
 public:
  virtual ~Agent() = default;
  Agent() = default;
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  // Tunables (declared in the constructor), settable until setup().
  Settings& settings() { return settings_; }
  const Settings& settings() const { return settings_; }

  void setup(const AgentContext& context) {
    context_ = context;
    DoSetup(context);
    ready_ = true;
  }
  bool ready() const { return ready_; }
  const AgentContext& context() const { return context_; }

  // One action in [-1, 1]^A for one observation: sampled for exploration,
  // or the policy's deterministic action for evaluation.
  virtual void act(const float* observation, bool deterministic, float* action) = 0;

  // One gradient step on every network from a minibatch.
  virtual UpdateLosses update(const Batch& batch) = 0;

  // The minibatch size this agent was configured with.
  virtual int batch_size() const = 0;

  // Everything learned (networks, targets, optimiser moments, temperature,
  // the agent's noise generator), so that a resumed run continues exactly.
  virtual void save_state(BinaryWriter& out) const = 0;
  virtual void load_state(BinaryReader& in) = 0;

  // Every loss of update() on `batch` (kept alive by the caller), with its
  // noise drawn once, so that a test can compare each gradient with finite
  // differences. Empty for an agent without analytic gradients.
  virtual std::vector<LossProbe> loss_probes(const Batch& /*batch*/) { return {}; }

 protected:
  virtual void DoSetup(const AgentContext& context) = 0;
  Settings settings_;

 private:
  AgentContext context_;
  bool ready_ = false;
};

}  // namespace uavbench::rl
