#include "uavbench/rl/agents/ddpg.hpp"

#include <algorithm>

#include "uavbench/rl/nn/random.hpp"

namespace uavbench::rl {

Ddpg::Ddpg() {
  auto& s = settings_;  // defaults are DdpgConfig's initialisers
  declare_network_settings(s, &config_, "actor and critic", "critic and actor");
  s.declare("exploration_noise", &config_.exploration_noise,
            "std of the Gaussian exploration noise on the [-1, 1] action; more explores more, lands less", 0.0,
            10.0);
}

void Ddpg::DoSetup(const AgentContext& context) {
  const int batch = config_.batch_size;
  std::mt19937_64 init_rng = make_generator(context.seed, RandomStream::kNetworkInit);
  const AdamConfig adam = adam_config(config_);  // one step size for actor and critic (Table II)
  DeterministicActorCritic::build(network_specs(config_, context, context.action_size, Activation::kTanh), adam, adam,
                                  batch, init_rng, &nets_, &scratch_);
  noise_.generator = make_generator(context.seed, RandomStream::kAgentNoise);
}

void Ddpg::act(const float* observation, bool deterministic, float* action) {
  act_deterministic(nets_.actor, scratch_.actor_single, observation, context().observation_size, context().action_size,
                    static_cast<float>(config_.exploration_noise), noise_, deterministic, action);
}

UpdateLosses Ddpg::update(const Batch& batch) {
  UpdateLosses losses;
  // 1. Target y.
  compute_target(batch);

  // 2. Critic loss J_Q and one Adam step.
  losses.critic = critic_loss(batch, true);
  nets_.q_optimizer.step(nets_.q.parameters(), nets_.q.gradients());

  // 3. Actor loss J_mu through the freshly updated critic.
  losses.actor = actor_loss(batch, true);
  nets_.actor_optimizer.step(nets_.actor.parameters(), nets_.actor.gradients());
  losses.actor_step = true;
  losses.q = scratch_.q.output().row(0).mean();  // Q(s, mu(s)), kept by the backward pass
  losses.cloned = scratch_.cloning.cloned_share(static_cast<float>(config_.bc_weight), batch);

  // 4. Polyak averaging of both targets.
  const float tau = static_cast<float>(config_.tau);
  nets_.q_target.polyak_update(nets_.q, tau);
  nets_.actor_target.polyak_update(nets_.actor, tau);
  return losses;
}

void Ddpg::compute_target(const Batch& batch) {
  const float gamma = static_cast<float>(config_.gamma);
  Scratch& s = scratch_;

  // a' = mu_target(s'), written straight into the target critic's input rows.
  s.actor_target.input() = batch.next_observations;
  nets_.actor_target.forward(s.actor_target);
  forward_critic(nets_.q_target, s.q_target, batch.next_observations, s.actor_target.output());
  const auto q_next_target = s.q_target.output().row(0).array();

  // y = r + gamma (1 - d) Q_target(s', mu_target(s'))
  s.target = (batch.rewards.array() + gamma * (1.0f - batch.dones.array()) * q_next_target).matrix();
}

double Ddpg::critic_loss(const Batch& batch, bool gradients) {
  // J_Q = mean 1/2 (Q - y)²;  dJ_Q/dQ = (Q - y) / B
  return rl::critic_loss(&nets_.q, &scratch_.q, 1, batch, scratch_.target, gradients);
}

double Ddpg::actor_loss(const Batch& batch, bool gradients) {
  // J_mu = -mean Q(s, mu(s));  dJ/dQ = -1/B, back through the critic's action input to the actor
  return deterministic_actor_loss(nets_.actor, scratch_.actor, nets_.q, scratch_.q, batch, gradients, &scratch_.cloning,
                                  static_cast<float>(config_.bc_weight));
}

std::vector<LossProbe> Ddpg::loss_probes(const Batch& batch) {
  compute_target(batch);
  return {{"ddpg q", &nets_.q.parameters(), &nets_.q.gradients(),
           [this, &batch](bool gradients) { return critic_loss(batch, gradients); }},
          {"ddpg actor", &nets_.actor.parameters(), &nets_.actor.gradients(),
           [this, &batch](bool gradients) { return actor_loss(batch, gradients); }}};
}

template <typename Self, typename Visit>
void Ddpg::visit_state(Self& self, const Visit& visit) {
  auto& nets = self.nets_;
  visit(nets.actor, "actor");
  visit(nets.q, "q");
  visit(nets.actor_target, "actor_target");
  visit(nets.q_target, "q_target");
  visit(nets.actor_optimizer, "actor");
  visit(nets.q_optimizer, "q");
  visit(self.noise_, "noise");
}

// The two walks ActorCriticAgent makes: save (const) and load.
template void Ddpg::visit_state(const Ddpg&, const StateWriter&);
template void Ddpg::visit_state(Ddpg&, const StateReader&);

}  // namespace uavbench::rl
