#pragma once

#include <random>

#include "uavbench/rl/agents/actor_critic.hpp"
#include "uavbench/rl/agents/agent.hpp"

namespace uavbench::rl {

// Tunables of DDPG; network sizes, optimiser and smoothing as the paper's
// Table II (the paper trains its DDPG baseline with the same values).
struct DdpgConfig : NetworkConfig {
  double exploration_noise = 0.1;  // std of the Gaussian action noise, in [-1, 1] units (CleanRL's 0.1)
};

// Deep deterministic policy gradient (Lillicrap et al. 2016): a
// deterministic actor mu(s) in [-1, 1] (tanh output), one critic, target
// copies of both, Gaussian exploration noise. Same skeleton as sac.cpp, so
// that a diff of the two shows only the algorithm.
//
// update() is, for a minibatch (s, a, r, s', d):
//   1. target          y = r + gamma (1 - d) Q_target(s', mu_target(s'))
//   2. critic loss     J_Q = mean 1/2 (Q(s, a) - y)²
//   3. actor loss      J_mu = -mean Q(s, mu(s))
//   4. Polyak          target <- tau online + (1 - tau) target, for critic and actor
class Ddpg : public ActorCriticAgent<Ddpg> {
 public:
  Ddpg();

  void act(const float* observation, bool deterministic, float* action) override;
  UpdateLosses update(const Batch& batch) override;
  std::vector<LossProbe> loss_probes(const Batch& batch) override;

  // The steps of update(), public for the gradient checks.
  void compute_target(const Batch& batch);
  const RowVector& target() const { return scratch_.target; }
  double critic_loss(const Batch& batch, bool gradients);
  double actor_loss(const Batch& batch, bool gradients);

  const DdpgConfig& config() const { return config_; }
  Mlp& actor() { return nets_.actor; }
  Mlp& q() { return nets_.q; }

 protected:
  void DoSetup(const AgentContext& context) override;

 private:
  friend class ActorCriticAgent<Ddpg>;
  using Networks = DeterministicActorCritic::Networks;
  using Scratch = DeterministicActorCritic::Scratch;

  DdpgConfig config_;
  Networks nets_;
  Scratch scratch_;
  GaussianNoise noise_;  // exploration

  // The saved state, in file order, for save_state and load_state alike.
  template <typename Self, typename Visit>
  static void visit_state(Self& self, const Visit& visit);
};

}  // namespace uavbench::rl
