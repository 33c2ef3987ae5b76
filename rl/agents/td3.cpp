// TD3 (Fujimoto et al. 2018, "Addressing Function Approximation Error in
// Actor-Critic Methods"): DDPG with twin critics and the minimum of their
// targets, target policy smoothing, and delayed actor updates. The worked
// example of docs/adding-an-agent.md: one file, one line in
// agent_registry.cpp, one in rl/CMakeLists.txt.
#include <algorithm>
#include <memory>
#include <random>

#include "uavbench/rl/agents/actor_critic.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/nn/random.hpp"

namespace uavbench::rl {

namespace {

struct Td3Config : NetworkConfig {
  double exploration_noise = 0.1;  // std of the acting noise, [-1, 1] units
  double policy_noise = 0.2;       // std of the target smoothing noise (paper: 0.2)
  double noise_clip = 0.5;         // bound of that noise (paper: 0.5)
  int policy_delay = 2;            // critic updates per actor update (paper: 2)
};

// update(), for a minibatch (s, a, r, s', d):
//   1. target    a' = clip(mu_target(s') + clip(N(0, policy_noise²), ±noise_clip), ±1)
//                y  = r + gamma (1 - d) min_i Q_i_target(s', a')
//   2. critics   J_Q = sum_i mean 1/2 (Q_i(s, a) - y)²
//   every policy_delay updates:
//   3. actor     J_mu = -mean Q_1(s, mu(s))
//   4. Polyak    all three targets
class Td3 : public ActorCriticAgent<Td3> {
 public:
  Td3() {
    auto& s = settings_;
    declare_network_settings(s, &config_, "actor and critics", "critics and actor");
    s.declare("exploration_noise", &config_.exploration_noise, "std of the acting noise", 0.0, 10.0);
    s.declare("policy_noise", &config_.policy_noise, "std of the target policy smoothing noise", 0.0, 10.0);
    s.declare("noise_clip", &config_.noise_clip, "bound of the target smoothing noise", 0.0, 10.0);
    s.declare("policy_delay", &config_.policy_delay, "critic updates per actor update", 1, 100);
  }

  void act(const float* observation, bool deterministic, float* action) override {
    const int act = context().action_size;
    scratch_.actor_single.input() = Eigen::Map<const Matrix>(observation, context().observation_size, 1);
    nets_.actor.forward(scratch_.actor_single);
    for (int j = 0; j < act; ++j) {
      const float mu = scratch_.actor_single.output()(j, 0);
      const float noise = static_cast<float>(config_.exploration_noise) * noise_();
      action[j] = deterministic ? mu : std::clamp(mu + noise, -1.0f, 1.0f);
    }
  }

  UpdateLosses update(const Batch& batch) override {
    UpdateLosses losses;
    // 1. Target with policy smoothing and the minimum of the twin target critics.
    compute_target(batch);

    // 2. Twin critic losses and one Adam step per critic.
    losses.critic = critic_loss(nets_.q, scratch_.q, batch, scratch_.target, true);
    step(nets_.q_optimizer, nets_.q);

    if (++updates_ % config_.policy_delay != 0) return losses;

    // 3. Delayed actor update through Q_1: J_mu = -mean Q_1(s, mu(s)).
    losses.actor = deterministic_actor_loss(nets_.actor, scratch_.actor, nets_.q[0], scratch_.q[0], batch, true,
                                            &scratch_.cloning, static_cast<float>(config_.bc_weight));
    nets_.actor_optimizer.step(nets_.actor.parameters(), nets_.actor.gradients());
    losses.actor_step = true;
    losses.q = scratch_.q[0].output().row(0).mean();  // Q_1(s, mu(s)), kept by the backward pass
    losses.cloned = scratch_.cloning.cloned_share(static_cast<float>(config_.bc_weight), batch);

    // 4. Polyak averaging of the three targets.
    const float tau = static_cast<float>(config_.tau);
    polyak_update(nets_.q_target, nets_.q, tau);
    nets_.actor_target.polyak_update(nets_.actor, tau);
    return losses;
  }

  std::vector<LossProbe> loss_probes(const Batch& batch) override {
    compute_target(batch);
    const auto critic = [this, &batch](bool gradients) {
      return critic_loss(nets_.q, scratch_.q, batch, scratch_.target, gradients);
    };
    const auto actor = [this, &batch](bool gradients) {
      return deterministic_actor_loss(nets_.actor, scratch_.actor, nets_.q[0], scratch_.q[0], batch, gradients,
                                      &scratch_.cloning, static_cast<float>(config_.bc_weight));
    };
    return {{"td3 q1", &nets_.q[0].parameters(), &nets_.q[0].gradients(), critic},
            {"td3 q2", &nets_.q[1].parameters(), &nets_.q[1].gradients(), critic},
            {"td3 actor", &nets_.actor.parameters(), &nets_.actor.gradients(), actor}};
  }

 protected:
  void DoSetup(const AgentContext& context) override {
    const int batch = config_.batch_size;
    const auto [actor, critic] = network_specs(config_, context, context.action_size, Activation::kTanh);
    std::mt19937_64 init_rng = make_generator(context.seed, RandomStream::kNetworkInit);
    nets_.actor = initialized_network(actor, init_rng);
    for (Mlp& q : nets_.q) q = initialized_network(critic, init_rng);
    nets_.actor_target = nets_.actor;
    nets_.q_target = nets_.q;
    nets_.actor_optimizer = make_optimizer(config_, nets_.actor);
    for (int i = 0; i < 2; ++i) nets_.q_optimizer[i] = make_optimizer(config_, nets_.q[i]);
    scratch_.actor = MlpWorkspace(actor, batch);
    scratch_.actor_target = MlpWorkspace(actor, batch);
    scratch_.actor_single = MlpWorkspace(actor, 1);
    for (int i = 0; i < 2; ++i) {
      scratch_.q[i] = MlpWorkspace(critic, batch);
      scratch_.q_target[i] = MlpWorkspace(critic, batch);
    }
    scratch_.next_action = Matrix::Zero(context.action_size, batch);
    scratch_.target = RowVector::Zero(batch);
    scratch_.cloning = BehaviourCloning(critic, context.action_size, batch);
    noise_.generator = make_generator(context.seed, RandomStream::kAgentNoise);
  }

 private:
  friend class ActorCriticAgent<Td3>;
  // y = r + gamma (1 - d) min_i Q_i_target(s', a'),
  // a' = clip(mu_target(s') + clip(N(0, policy_noise²), ±noise_clip), ±1).
  void compute_target(const Batch& batch) {
    const float gamma = static_cast<float>(config_.gamma);
    const float clip = static_cast<float>(config_.noise_clip);
    Scratch& s = scratch_;
    s.actor_target.input() = batch.next_observations;
    nets_.actor_target.forward(s.actor_target);
    for (Eigen::Index i = 0; i < s.next_action.size(); ++i) {
      const float noise = std::clamp(static_cast<float>(config_.policy_noise) * noise_(), -clip, clip);
      s.next_action.data()[i] = std::clamp(s.actor_target.output().data()[i] + noise, -1.0f, 1.0f);
    }
    forward_critics(nets_.q_target, s.q_target, batch.next_observations, s.next_action);
    const auto min_q_next_target = s.q_target[0].output().row(0).array().min(s.q_target[1].output().row(0).array());
    s.target = (batch.rewards.array() + gamma * (1.0f - batch.dones.array()) * min_q_next_target).matrix();
  }

  // The saved state, in file order, for save_state and load_state alike.
  template <typename Self, typename Visit>
  static void visit_state(Self& self, const Visit& visit) {
    auto& nets = self.nets_;
    visit(nets.actor, "actor");
    for (int i = 0; i < 2; ++i) visit(nets.q[i], kCriticNames[i]);
    visit(nets.actor_target, "actor_target");
    for (int i = 0; i < 2; ++i) visit(nets.q_target[i], kTargetCriticNames[i]);
    visit(nets.actor_optimizer, "actor");
    for (int i = 0; i < 2; ++i) visit(nets.q_optimizer[i], kCriticNames[i]);
    visit(self.updates_, "updates");
    visit(self.noise_, "noise");
  }

  struct Networks {
    Mlp actor, actor_target;
    Twin<Mlp> q, q_target;
    Adam actor_optimizer;
    Twin<Adam> q_optimizer;
  };
  struct Scratch {
    MlpWorkspace actor, actor_target, actor_single;
    Twin<MlpWorkspace> q, q_target;
    Matrix next_action;
    RowVector target;
    BehaviourCloning cloning;
  };
  Td3Config config_;
  Networks nets_;
  Scratch scratch_;
  std::uint64_t updates_ = 0;
  GaussianNoise noise_;
};

}  // namespace

std::unique_ptr<Agent> make_td3() { return std::make_unique<Td3>(); }

}  // namespace uavbench::rl
