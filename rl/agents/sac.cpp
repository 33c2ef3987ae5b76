#include "uavbench/rl/agents/sac.hpp"

#include <cmath>

#include "uavbench/rl/nn/random.hpp"

namespace uavbench::rl {

Sac::Sac() {
  auto& s = settings_;  // defaults are SacConfig's initialisers (Table II)
  declare_network_settings(s, &config_, "actor and critics", "critics, actor and temperature");
  s.declare("initial_alpha", &config_.initial_alpha, "entropy temperature at the start (SB3, CleanRL: 1)", 1e-6, 1e3);
  s.declare("target_entropy", &config_.target_entropy,
            "target entropy of the temperature loss; unset, -dim(A) of the environment (Table II: -1 for the "
            "UAV's one torque; -3 on Hopper); higher keeps exploring longer",
            -100.0, 100.0);
  s.declare("policy_average_tau", &config_.policy_average_tau,
            "not in the paper: > 0 makes the deterministic policy a Polyak average of the actor at this rate "
            "(1e-4 averages over ~10^4 updates); 0 = the paper's SAC",
            0.0, 1.0);
  s.declare("explore_with_average", &config_.explore_with_average,
            "not in the paper: with policy_average_tau > 0, exploration samples around the averaged actor "
            "instead of the current one");
}

bool Sac::averages_policy() const { return config_.policy_average_tau > 0.0; }

void Sac::DoSetup(const AgentContext& context) {
  const int act = context.action_size;
  // SB3's "auto": the temperature aims at -dim(A). A fixed default would fit
  // one environment only: on a task with more actuators than the UAV's one,
  // -1 keeps alpha too high and each actuator explores too widely.
  if (!settings_.was_set("target_entropy")) config_.target_entropy = -static_cast<double>(act);
  const int batch = config_.batch_size;
  // Actor: s -> [mu; l] (2A outputs, squashed_gaussian.hpp). Critics: [s; a] -> Q.
  const auto [actor, critic] = network_specs(config_, context, 2 * act, Activation::kIdentity);

  std::mt19937_64 init_rng = make_generator(context.seed, RandomStream::kNetworkInit);
  nets_.actor = initialized_network(actor, init_rng);
  for (Mlp& q : nets_.q) q = initialized_network(critic, init_rng);
  nets_.q_target = nets_.q;  // Algorithm 1, line 2: theta_i_target <- theta_i
  if (averages_policy()) nets_.actor_average = nets_.actor;
  nets_.log_alpha = Vector::Constant(1, static_cast<float>(std::log(config_.initial_alpha)));
  nets_.actor_optimizer = make_optimizer(config_, nets_.actor);
  for (int i = 0; i < 2; ++i) nets_.q_optimizer[i] = make_optimizer(config_, nets_.q[i]);
  nets_.alpha_optimizer = Adam(1, adam_config(config_));

  scratch_.actor = MlpWorkspace(actor, batch);
  for (int i = 0; i < 2; ++i) {
    scratch_.q[i] = MlpWorkspace(critic, batch);
    scratch_.q_target[i] = MlpWorkspace(critic, batch);
  }
  scratch_.actor_single = MlpWorkspace(actor, 1);
  if (averages_policy()) scratch_.actor_average_single = MlpWorkspace(actor, 1);
  scratch_.policy = SquashedGaussian(act, batch);
  scratch_.policy_single = SquashedGaussian(act, 1);
  scratch_.next_noise = Matrix::Zero(act, batch);
  scratch_.noise = Matrix::Zero(act, batch);
  scratch_.single_noise = Matrix::Zero(act, 1);
  scratch_.soft_target = RowVector::Zero(batch);
  scratch_.min_q = RowVector::Zero(batch);
  scratch_.log_prob_gradient = RowVector::Zero(batch);
  scratch_.action_gradient = Matrix::Zero(act, batch);
  scratch_.actor_output_gradient = Matrix::Zero(2 * act, batch);
  scratch_.log_alpha_gradient = Vector::Zero(1);
  scratch_.last_log_prob = RowVector::Zero(batch);
  scratch_.cloning = BehaviourCloning(critic, act, batch);
  noise_.generator = make_generator(context.seed, RandomStream::kAgentNoise);
}

float Sac::alpha() const { return std::exp(nets_.log_alpha[0]); }

void Sac::act(const float* observation, bool deterministic, float* action) {
  const int obs = context().observation_size;
  const int act = context().action_size;
  if (deterministic && averages_policy()) {
    scratch_.actor_average_single.input() = Eigen::Map<const Matrix>(observation, obs, 1);
    nets_.actor_average.forward(scratch_.actor_average_single);
    const Matrix& out = scratch_.actor_average_single.output();
    for (int j = 0; j < act; ++j) action[j] = std::tanh(out(j, 0));  // a = tanh(mu_avg)
    return;
  }
  const bool from_average = averages_policy() && config_.explore_with_average;
  MlpWorkspace& single = from_average ? scratch_.actor_average_single : scratch_.actor_single;
  single.input() = Eigen::Map<const Matrix>(observation, obs, 1);
  (from_average ? nets_.actor_average : nets_.actor).forward(single);
  const Matrix& out = single.output();
  if (deterministic) {
    for (int j = 0; j < act; ++j) action[j] = std::tanh(out(j, 0));  // a = tanh(mu)
    return;
  }
  for (int j = 0; j < act; ++j) scratch_.single_noise(j, 0) = noise_();
  scratch_.policy_single.forward(out, scratch_.single_noise);
  for (int j = 0; j < act; ++j) action[j] = scratch_.policy_single.action()(j, 0);
}

UpdateLosses Sac::update(const Batch& batch) {
  noise_.fill(&scratch_.next_noise);
  noise_.fill(&scratch_.noise);
  return update_with_noise(batch, scratch_.next_noise, scratch_.noise);
}

UpdateLosses Sac::update_with_noise(const Batch& batch, const Matrix& next_noise, const Matrix& noise) {
  UpdateLosses losses;
  // 1. Soft target y (no gradient flows through it).
  compute_soft_target(batch, next_noise);

  // 2. Critic loss J_Q and one Adam step per critic (Algorithm 1, line 20).
  losses.critic = critic_loss(batch, true);
  step(nets_.q_optimizer, nets_.q);

  // 3. Actor loss J_pi through the freshly updated critics (line 21).
  losses.actor = actor_loss(batch, noise, true);
  nets_.actor_optimizer.step(nets_.actor.parameters(), nets_.actor.gradients());
  losses.actor_step = true;
  losses.q = scratch_.min_q.mean();
  losses.cloned = scratch_.cloning.cloned_share(static_cast<float>(config_.bc_weight), batch);

  // 4. Temperature loss J(alpha) (line 22).
  losses.temperature = temperature_loss(true);
  nets_.alpha_optimizer.step(nets_.log_alpha, scratch_.log_alpha_gradient);
  losses.alpha = alpha();

  // 5. Polyak averaging of the target critics (line 23).
  polyak_update(nets_.q_target, nets_.q, static_cast<float>(config_.tau));

  // 6. The averaged deterministic policy: the current actor's weights move
  // by a few percent between evaluations, enough to flip a path that must hit a
  // 0.4 m square 28 m away between landing and missing; their average does not.
  if (averages_policy()) nets_.actor_average.polyak_update(nets_.actor, static_cast<float>(config_.policy_average_tau));
  return losses;
}

void Sac::sample_policy(const Matrix& observations, const Matrix& noise) {
  scratch_.actor.input() = observations;
  nets_.actor.forward(scratch_.actor);
  scratch_.policy.forward(scratch_.actor.output(), noise);
}

void Sac::compute_soft_target(const Batch& batch, const Matrix& next_noise) {
  const float gamma = static_cast<float>(config_.gamma);
  const float alpha_now = alpha();
  Scratch& s = scratch_;

  // a' ~ pi(.|s'), with log pi(a'|s').
  sample_policy(batch.next_observations, next_noise);
  const Matrix& next_action = s.policy.action();
  const RowVector& next_log_pi = s.policy.log_prob();

  // Q_i_target(s', a'): the actor's actions go straight into the critics' input rows.
  forward_critics(nets_.q_target, s.q_target, batch.next_observations, next_action);
  const auto q1_next_target = s.q_target[0].output().row(0).array();
  const auto q2_next_target = s.q_target[1].output().row(0).array();

  // y = r + gamma (1 - d) (min_i Q_i_target(s', a') - alpha log pi(a'|s'))
  const auto min_q_next_target = q1_next_target.min(q2_next_target);
  s.soft_target = (batch.rewards.array() +
                   gamma * (1.0f - batch.dones.array()) * (min_q_next_target - alpha_now * next_log_pi.array()))
                      .matrix();
}

double Sac::critic_loss(const Batch& batch, bool gradients) {
  // J_Q = mean 1/2 (Q_1 - y)² + mean 1/2 (Q_2 - y)²;  dJ_Q/dQ_i = (Q_i - y) / B
  return rl::critic_loss(nets_.q, scratch_.q, batch, scratch_.soft_target, gradients);
}

double Sac::actor_loss(const Batch& batch, const Matrix& noise, bool gradients) {
  const int act = context().action_size;
  const float inverse_batch = 1.0f / static_cast<float>(batch.size());
  const float alpha_now = alpha();
  Scratch& s = scratch_;

  // a~ ~ pi(.|s), reparameterised: a~ = tanh(mu(s) + sigma(s) eps).
  sample_policy(batch.observations, noise);
  const RowVector& log_pi = s.policy.log_prob();
  s.last_log_prob = log_pi;

  // Q_i(s, a~), the actions written straight into the critics' input rows.
  forward_critics(nets_.q, s.q, batch.observations, s.policy.action());
  const auto q1_pi = s.q[0].output().row(0).array();
  const auto q2_pi = s.q[1].output().row(0).array();
  s.min_q = q1_pi.min(q2_pi).matrix();

  // J_pi = mean (alpha log pi(a~|s) - min_i Q_i(s, a~))
  double loss = inverse_batch * (alpha_now * log_pi.array() - s.min_q.array()).sum();
  // + L_BC with pi(s) = tanh(mu(s)), the deterministic action (BehaviourCloning).
  const float bc_weight = static_cast<float>(config_.bc_weight);
  const bool clones = s.cloning.active(bc_weight, batch);
  if (clones) {
    s.cloning.deterministic_action = s.actor.output().topRows(act).array().tanh().matrix();
    loss += s.cloning.loss(nets_.q[0], batch, s.cloning.deterministic_action, bc_weight, gradients);
  }
  if (!gradients) return loss;

  // dJ/dQ_i = -1/B where Q_i is the minimum (Q_1 on ties), 0 elsewhere;
  // back through each critic to its action input (critic weights untouched).
  const auto q1_is_min = (q1_pi <= q2_pi).cast<float>();
  s.q[0].output_gradient().row(0) = (-inverse_batch * q1_is_min).matrix();
  s.q[1].output_gradient().row(0) = (-inverse_batch * (1.0f - q1_is_min)).matrix();
  nets_.q[0].backward(s.q[0], BackwardMode::kInput);
  nets_.q[1].backward(s.q[1], BackwardMode::kInput);
  s.action_gradient = s.q[0].input_gradient().bottomRows(act) + s.q[1].input_gradient().bottomRows(act);

  // dJ/dlog pi = alpha / B; then through the squashed Gaussian to [mu; l], and the actor.
  s.log_prob_gradient.setConstant(alpha_now * inverse_batch);
  s.policy.backward(s.action_gradient, s.log_prob_gradient, &s.actor.output_gradient());
  // dL_BC/dmu = dL_BC/dpi (1 - tanh²(mu)).
  if (clones) {
    s.actor.output_gradient().topRows(act).array() +=
        s.cloning.action_gradient.array() * (1.0f - s.cloning.deterministic_action.array().square());
  }
  nets_.actor.backward(s.actor, BackwardMode::kParameters);
  return loss;
}

double Sac::temperature_loss(bool gradient) {
  const float alpha_now = alpha();
  const float target_entropy = static_cast<float>(config_.target_entropy);
  const double mean_log_pi_plus_target = (scratch_.last_log_prob.array() + target_entropy).mean();
  // J(alpha) = mean(-alpha (log pi + H));  dJ/dlog alpha = -alpha mean(log pi + H)
  if (gradient) scratch_.log_alpha_gradient[0] = static_cast<float>(-alpha_now * mean_log_pi_plus_target);
  return -alpha_now * mean_log_pi_plus_target;
}

std::vector<LossProbe> Sac::loss_probes(const Batch& batch) {
  noise_.fill(&scratch_.next_noise);
  noise_.fill(&scratch_.noise);
  compute_soft_target(batch, scratch_.next_noise);
  const auto critic = [this, &batch](bool gradients) { return critic_loss(batch, gradients); };
  const auto actor = [this, &batch](bool gradients) { return actor_loss(batch, scratch_.noise, gradients); };
  // J(alpha) reads log pi of the last actor loss.
  const auto temperature = [this, &batch](bool gradient) {
    actor_loss(batch, scratch_.noise, false);
    return temperature_loss(gradient);
  };
  return {{"sac q1", &nets_.q[0].parameters(), &nets_.q[0].gradients(), critic},
          {"sac q2", &nets_.q[1].parameters(), &nets_.q[1].gradients(), critic},
          {"sac actor", &nets_.actor.parameters(), &nets_.actor.gradients(), actor},
          {"sac log_alpha", &nets_.log_alpha, &scratch_.log_alpha_gradient, temperature}};
}

template <typename Self, typename Visit>
void Sac::visit_state(Self& self, const Visit& visit) {
  auto& nets = self.nets_;
  visit(nets.actor, "actor");
  for (int i = 0; i < 2; ++i) visit(nets.q[i], kCriticNames[i]);
  for (int i = 0; i < 2; ++i) visit(nets.q_target[i], kTargetCriticNames[i]);
  visit(nets.log_alpha, "log_alpha");
  visit(nets.actor_optimizer, "actor");
  for (int i = 0; i < 2; ++i) visit(nets.q_optimizer[i], kCriticNames[i]);
  visit(nets.alpha_optimizer, "log_alpha");
  visit(self.noise_, "noise");
  if (self.averages_policy()) visit(nets.actor_average, "actor_average");  // after the rest: older checkpoints stay readable
}

// The two walks ActorCriticAgent makes: save (const) and load.
template void Sac::visit_state(const Sac&, const StateWriter&);
template void Sac::visit_state(Sac&, const StateReader&);

}  // namespace uavbench::rl
