#pragma once

#include <random>

#include "uavbench/rl/agents/actor_critic.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/nn/squashed_gaussian.hpp"

namespace uavbench::rl {

// Tunables of SAC; defaults are the paper's Table II.
struct SacConfig : NetworkConfig {
  double initial_alpha = 1.0;   // SB3's and CleanRL's start (log alpha = 0)
  double target_entropy = -1.0; // unless set, setup() makes it -dim(A): -1 for the UAV's one torque
  // Not in the paper: when > 0, the deterministic policy (evaluations and
  // the saved policy) is a Polyak average of the actor's weights with this
  // rate, while exploration keeps the current actor. 0 = the paper's SAC.
  double policy_average_tau = 0.0;
  // Not in the paper: with the average on, exploration samples around the
  // averaged actor too (its mean and spread), so that a dip of the current
  // actor does not fly; the updates still train the current actor. SAC is
  // off-policy, so its losses are unchanged.
  bool explore_with_average = false;
};

// Soft actor-critic (Haarnoja et al. 2018; paper, Section II-A) with twin
// soft Q-networks, the minimum of the two in both losses, and a learned
// temperature alpha. Observations carry the goal; HER, if any, is done by
// the replay side, so SACHER is this agent fed by a relabelling buffer.
//
// update() is, for a minibatch (s, a, r, s', d):
//   1. soft target     y = r + gamma (1 - d) (min_i Q_i_target(s', a') - alpha log pi(a'|s')),  a' ~ pi(.|s')
//   2. critic loss     J_Q = sum_i mean 1/2 (Q_i(s, a) - y)²                  (eq. loss1)
//   3. actor loss      J_pi = mean (alpha log pi(a~|s) - min_i Q_i(s, a~)),  a~ ~ pi(.|s)   (eq. loss2)
//   4. temperature     J(alpha) = mean (-alpha (log pi(a~|s) + H_target))      (Section II-C)
//   5. Polyak          theta_i_target <- tau theta_i + (1 - tau) theta_i_target
//   6. (optional)      phi_avg <- tau_avg phi + (1 - tau_avg) phi_avg, the deterministic policy
class Sac : public ActorCriticAgent<Sac> {
 public:
  Sac();

  void act(const float* observation, bool deterministic, float* action) override;
  UpdateLosses update(const Batch& batch) override;
  std::vector<LossProbe> loss_probes(const Batch& batch) override;

  // The update with its Gaussian noise given (A x B each): `next_noise`
  // draws a' ~ pi(.|s'), `noise` draws a~ ~ pi(.|s). update() draws both.
  UpdateLosses update_with_noise(const Batch& batch, const Matrix& next_noise, const Matrix& noise);

  // The steps of update_with_noise, public for the gradient checks. Each
  // loss function returns its value and, when asked, writes the gradients of
  // its own parameters (critics, actor, log alpha), touching nothing else.
  void compute_soft_target(const Batch& batch, const Matrix& next_noise);
  const RowVector& soft_target() const { return scratch_.soft_target; }
  double critic_loss(const Batch& batch, bool gradients);
  double actor_loss(const Batch& batch, const Matrix& noise, bool gradients);
  // Uses log pi of the last actor_loss().
  double temperature_loss(bool gradient);

  const SacConfig& config() const { return config_; }
  bool averages_policy() const;
  Mlp& actor() { return nets_.actor; }
  Mlp& q1() { return nets_.q[0]; }
  Mlp& q2() { return nets_.q[1]; }
  const Mlp& q1_target() const { return nets_.q_target[0]; }
  const Mlp& q2_target() const { return nets_.q_target[1]; }
  float alpha() const;
  Vector& log_alpha() { return nets_.log_alpha; }
  const Vector& log_alpha_gradient() const { return scratch_.log_alpha_gradient; }

 protected:
  void DoSetup(const AgentContext& context) override;

 private:
  friend class ActorCriticAgent<Sac>;
  // Learned state: saved in checkpoints.
  struct Networks {
    Mlp actor;
    Twin<Mlp> q, q_target;
    Mlp actor_average;  // used and saved only when policy_average_tau > 0
    Vector log_alpha;  // one entry; alpha = exp(log_alpha) stays positive
    Adam actor_optimizer;
    Twin<Adam> q_optimizer;
    Adam alpha_optimizer;
  };
  // Per-update storage: sized in setup, never saved.
  struct Scratch {
    MlpWorkspace actor;
    Twin<MlpWorkspace> q, q_target;
    MlpWorkspace actor_single;  // batch of one, for act()
    MlpWorkspace actor_average_single;
    SquashedGaussian policy, policy_single;
    Matrix next_noise, noise, single_noise;
    RowVector soft_target, min_q, log_prob_gradient;
    Matrix action_gradient, actor_output_gradient;
    Vector log_alpha_gradient;
    RowVector last_log_prob;
    BehaviourCloning cloning;
  };

  // a = tanh(mu(s) + sigma(s) eps) and log pi(a|s) for a batch, in scratch_.policy.
  void sample_policy(const Matrix& observations, const Matrix& noise);

  // The saved state, in file order, for save_state and load_state alike.
  template <typename Self, typename Visit>
  static void visit_state(Self& self, const Visit& visit);

  SacConfig config_;
  Networks nets_;
  Scratch scratch_;
  GaussianNoise noise_;  // exploration and the policy's samples
};

}  // namespace uavbench::rl
