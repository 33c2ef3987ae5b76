#include "uavbench/rl/ddpg.hpp"

#include <algorithm>

#include "uavbench/rl/random.hpp"

namespace uavbench::rl {

Ddpg::Ddpg() {
  auto& s = settings_;  // defaults are DdpgConfig's initialisers
  s.declare("hidden_layers", &config_.hidden_layers, "hidden layers of actor and critic (Table II: 2)", 1, 16);
  s.declare("hidden_units", &config_.hidden_units, "units per hidden layer (Table II: 256)", 1, 4096);
  s.declare("activation", &config_.activation, "hidden activation (Table II: ReLU)", {"relu", "tanh"});
  s.declare("learning_rate", &config_.learning_rate, "Adam step size of critic and actor (Table II: 3e-4)", 1e-7,
            1.0);
  s.declare("gamma", &config_.gamma, "discount factor (Table II: 0.99)", 0.0, 1.0);
  s.declare("tau", &config_.tau, "target smoothing coefficient (Table II: 0.005)", 0.0, 1.0);
  s.declare("batch_size", &config_.batch_size, "minibatch size (Table II: 256)", 1, 65536);
  s.declare("exploration_noise", &config_.exploration_noise,
            "std of the Gaussian exploration noise on the [-1, 1] action; more explores more, lands less", 0.0,
            10.0);
}

void Ddpg::DoSetup(const AgentContext& context) {
  const int obs = context.observation_size;
  const int act = context.action_size;
  const int batch = config_.batch_size;
  const Activation hidden = parse_activation(config_.activation);
  const MlpSpec actor_spec =
      MlpSpec::uniform(obs, config_.hidden_layers, config_.hidden_units, act, hidden, Activation::kTanh);
  const MlpSpec critic_spec =
      MlpSpec::uniform(obs + act, config_.hidden_layers, config_.hidden_units, 1, hidden, Activation::kIdentity);

  std::mt19937_64 init_rng = make_generator(context.seed, RandomStream::kNetworkInit);
  nets_.actor = Mlp(actor_spec);
  nets_.q = Mlp(critic_spec);
  nets_.actor.initialize(init_rng);
  nets_.q.initialize(init_rng);
  nets_.actor_target = nets_.actor;
  nets_.q_target = nets_.q;
  AdamConfig adam;
  adam.learning_rate = config_.learning_rate;
  nets_.actor_optimizer = Adam(nets_.actor.parameter_count(), adam);
  nets_.q_optimizer = Adam(nets_.q.parameter_count(), adam);

  scratch_.actor = MlpWorkspace(actor_spec, batch);
  scratch_.q = MlpWorkspace(critic_spec, batch);
  scratch_.actor_target = MlpWorkspace(actor_spec, batch);
  scratch_.q_target = MlpWorkspace(critic_spec, batch);
  scratch_.actor_single = MlpWorkspace(actor_spec, 1);
  scratch_.target = RowVector::Zero(batch);
  noise_rng_ = make_generator(context.seed, RandomStream::kAgentNoise);
}

void Ddpg::act(const float* observation, bool deterministic, float* action) {
  const int obs = context().observation_size;
  const int act = context().action_size;
  scratch_.actor_single.input() = Eigen::Map<const Matrix>(observation, obs, 1);
  nets_.actor.forward(scratch_.actor_single);
  const float noise_std = static_cast<float>(config_.exploration_noise);
  for (int j = 0; j < act; ++j) {
    const float mu = scratch_.actor_single.output()(j, 0);
    // a = clip(mu(s) + N(0, sigma²), -1, 1) when exploring.
    action[j] = deterministic ? mu : std::clamp(mu + noise_std * normal_(noise_rng_), -1.0f, 1.0f);
  }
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

  // 4. Polyak averaging of both targets.
  const float tau = static_cast<float>(config_.tau);
  nets_.q_target.polyak_update(nets_.q, tau);
  nets_.actor_target.polyak_update(nets_.actor, tau);
  return losses;
}

void Ddpg::compute_target(const Batch& batch) {
  const int obs = context().observation_size;
  const int act = context().action_size;
  const float gamma = static_cast<float>(config_.gamma);
  Scratch& s = scratch_;

  // a' = mu_target(s'), written straight into the target critic's input rows.
  s.actor_target.input() = batch.next_observations;
  nets_.actor_target.forward(s.actor_target);
  s.q_target.input().topRows(obs) = batch.next_observations;
  s.q_target.input().bottomRows(act) = s.actor_target.output();
  nets_.q_target.forward(s.q_target);
  const auto q_next_target = s.q_target.output().row(0).array();

  // y = r + gamma (1 - d) Q_target(s', mu_target(s'))
  s.target = (batch.rewards.array() + gamma * (1.0f - batch.dones.array()) * q_next_target).matrix();
}

double Ddpg::critic_loss(const Batch& batch, bool gradients) {
  const int obs = context().observation_size;
  const int act = context().action_size;
  const float inverse_batch = 1.0f / static_cast<float>(batch.size());
  Scratch& s = scratch_;
  const auto y = s.target.array();

  s.q.input().topRows(obs) = batch.observations;
  s.q.input().bottomRows(act) = batch.actions;
  nets_.q.forward(s.q);
  const auto q = s.q.output().row(0).array();

  // J_Q = mean 1/2 (Q - y)²
  const double loss = 0.5 * inverse_batch * (q - y).square().sum();
  if (gradients) {
    s.q.output_gradient().row(0) = ((q - y) * inverse_batch).matrix();  // dJ_Q/dQ = (Q - y) / B
    nets_.q.backward(s.q, BackwardMode::kParameters);
  }
  return loss;
}

double Ddpg::actor_loss(const Batch& batch, bool gradients) {
  const int obs = context().observation_size;
  const int act = context().action_size;
  const float inverse_batch = 1.0f / static_cast<float>(batch.size());
  Scratch& s = scratch_;

  // mu(s), written straight into the critic's input rows.
  s.actor.input() = batch.observations;
  nets_.actor.forward(s.actor);
  s.q.input().topRows(obs) = batch.observations;
  s.q.input().bottomRows(act) = s.actor.output();
  nets_.q.forward(s.q);
  const auto q_mu = s.q.output().row(0).array();

  // J_mu = -mean Q(s, mu(s))
  const double loss = -inverse_batch * q_mu.sum();
  if (!gradients) return loss;

  // dJ/dQ = -1/B; back through the critic to its action input, then the actor.
  s.q.output_gradient().setConstant(-inverse_batch);
  nets_.q.backward(s.q, BackwardMode::kInput);
  s.actor.output_gradient() = s.q.input_gradient().bottomRows(act);
  nets_.actor.backward(s.actor, BackwardMode::kParameters);
  return loss;
}

void Ddpg::save_state(BinaryWriter& out) const {
  nets_.actor.save(out);
  nets_.q.save(out);
  nets_.actor_target.save(out);
  nets_.q_target.save(out);
  nets_.actor_optimizer.save(out);
  nets_.q_optimizer.save(out);
  save_generator(out, noise_rng_);
  save_distribution(out, normal_);
}

void Ddpg::load_state(BinaryReader& in) {
  nets_.actor.load(in, "actor");
  nets_.q.load(in, "q");
  nets_.actor_target.load(in, "actor_target");
  nets_.q_target.load(in, "q_target");
  nets_.actor_optimizer.load(in, "actor");
  nets_.q_optimizer.load(in, "q");
  load_generator(in, &noise_rng_);
  load_distribution(in, &normal_);
}

}  // namespace uavbench::rl
