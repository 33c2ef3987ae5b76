// TD3 (Fujimoto et al. 2018, "Addressing Function Approximation Error in
// Actor-Critic Methods"): DDPG with twin critics and the minimum of their
// targets, target policy smoothing, and delayed actor updates. The worked
// example of docs/adding-an-agent.md: one file, one line in
// agent_registry.cpp, one in rl/CMakeLists.txt.
#include <algorithm>
#include <memory>
#include <random>

#include "uavbench/rl/adam.hpp"
#include "uavbench/rl/agent.hpp"
#include "uavbench/rl/mlp.hpp"
#include "uavbench/rl/random.hpp"

namespace uavbench::rl {

namespace {

struct Td3Config {
  int hidden_layers = 2;
  int hidden_units = 256;
  double learning_rate = 3e-4;
  double gamma = 0.99;
  double tau = 0.005;
  int batch_size = 256;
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
class Td3 : public Agent {
 public:
  Td3() {
    auto& s = settings_;
    s.declare("hidden_layers", &config_.hidden_layers, "hidden layers of actor and critics", 1, 16);
    s.declare("hidden_units", &config_.hidden_units, "units per hidden layer", 1, 4096);
    s.declare("learning_rate", &config_.learning_rate, "Adam step size", 1e-7, 1.0);
    s.declare("gamma", &config_.gamma, "discount factor", 0.0, 1.0);
    s.declare("tau", &config_.tau, "target smoothing coefficient", 0.0, 1.0);
    s.declare("batch_size", &config_.batch_size, "minibatch size", 1, 65536);
    s.declare("exploration_noise", &config_.exploration_noise, "std of the acting noise", 0.0, 10.0);
    s.declare("policy_noise", &config_.policy_noise, "std of the target policy smoothing noise", 0.0, 10.0);
    s.declare("noise_clip", &config_.noise_clip, "bound of the target smoothing noise", 0.0, 10.0);
    s.declare("policy_delay", &config_.policy_delay, "critic updates per actor update", 1, 100);
  }

  int batch_size() const override { return config_.batch_size; }

  void act(const float* observation, bool deterministic, float* action) override {
    const int act = context().action_size;
    scratch_.actor_single.input() = Eigen::Map<const Matrix>(observation, context().observation_size, 1);
    nets_.actor.forward(scratch_.actor_single);
    for (int j = 0; j < act; ++j) {
      const float mu = scratch_.actor_single.output()(j, 0);
      const float noise = static_cast<float>(config_.exploration_noise) * normal_(noise_rng_);
      action[j] = deterministic ? mu : std::clamp(mu + noise, -1.0f, 1.0f);
    }
  }

  UpdateLosses update(const Batch& batch) override {
    const int obs = context().observation_size;
    const int act = context().action_size;
    const float inverse_batch = 1.0f / static_cast<float>(batch.size());
    const float gamma = static_cast<float>(config_.gamma);
    Scratch& s = scratch_;
    UpdateLosses losses;

    // 1. Target with policy smoothing and the minimum of the twin target critics.
    s.actor_target.input() = batch.next_observations;
    nets_.actor_target.forward(s.actor_target);
    const float clip = static_cast<float>(config_.noise_clip);
    for (Eigen::Index i = 0; i < s.next_action.size(); ++i) {
      const float noise = std::clamp(static_cast<float>(config_.policy_noise) * normal_(noise_rng_), -clip, clip);
      s.next_action.data()[i] = std::clamp(s.actor_target.output().data()[i] + noise, -1.0f, 1.0f);
    }
    s.q1_target.input().topRows(obs) = batch.next_observations;
    s.q1_target.input().bottomRows(act) = s.next_action;
    s.q2_target.input() = s.q1_target.input();
    nets_.q1_target.forward(s.q1_target);
    nets_.q2_target.forward(s.q2_target);
    const auto min_q_next_target = s.q1_target.output().row(0).array().min(s.q2_target.output().row(0).array());
    s.target = (batch.rewards.array() + gamma * (1.0f - batch.dones.array()) * min_q_next_target).matrix();

    // 2. Twin critic losses.
    s.q1.input().topRows(obs) = batch.observations;
    s.q1.input().bottomRows(act) = batch.actions;
    s.q2.input() = s.q1.input();
    nets_.q1.forward(s.q1);
    nets_.q2.forward(s.q2);
    const auto y = s.target.array();
    const auto q1 = s.q1.output().row(0).array();
    const auto q2 = s.q2.output().row(0).array();
    losses.critic = 0.5 * inverse_batch * ((q1 - y).square().sum() + (q2 - y).square().sum());
    s.q1.output_gradient().row(0) = ((q1 - y) * inverse_batch).matrix();
    s.q2.output_gradient().row(0) = ((q2 - y) * inverse_batch).matrix();
    nets_.q1.backward(s.q1, BackwardMode::kParameters);
    nets_.q2.backward(s.q2, BackwardMode::kParameters);
    nets_.q1_optimizer.step(nets_.q1.parameters(), nets_.q1.gradients());
    nets_.q2_optimizer.step(nets_.q2.parameters(), nets_.q2.gradients());

    if (++updates_ % config_.policy_delay != 0) return losses;

    // 3. Delayed actor update through Q_1.
    s.actor.input() = batch.observations;
    nets_.actor.forward(s.actor);
    s.q1.input().bottomRows(act) = s.actor.output();
    nets_.q1.forward(s.q1);
    losses.actor = -inverse_batch * s.q1.output().row(0).sum();
    s.q1.output_gradient().setConstant(-inverse_batch);
    nets_.q1.backward(s.q1, BackwardMode::kInput);
    s.actor.output_gradient() = s.q1.input_gradient().bottomRows(act);
    nets_.actor.backward(s.actor, BackwardMode::kParameters);
    nets_.actor_optimizer.step(nets_.actor.parameters(), nets_.actor.gradients());

    // 4. Polyak averaging of the three targets.
    const float tau = static_cast<float>(config_.tau);
    nets_.q1_target.polyak_update(nets_.q1, tau);
    nets_.q2_target.polyak_update(nets_.q2, tau);
    nets_.actor_target.polyak_update(nets_.actor, tau);
    return losses;
  }

  void save_state(BinaryWriter& out) const override {
    for (const Mlp* net : {&nets_.actor, &nets_.q1, &nets_.q2, &nets_.actor_target, &nets_.q1_target, &nets_.q2_target}) {
      net->save(out);
    }
    nets_.actor_optimizer.save(out);
    nets_.q1_optimizer.save(out);
    nets_.q2_optimizer.save(out);
    out.write_u64(updates_);
    save_generator(out, noise_rng_);
    save_distribution(out, normal_);
  }

  void load_state(BinaryReader& in) override {
    nets_.actor.load(in, "actor");
    nets_.q1.load(in, "q1");
    nets_.q2.load(in, "q2");
    nets_.actor_target.load(in, "actor_target");
    nets_.q1_target.load(in, "q1_target");
    nets_.q2_target.load(in, "q2_target");
    nets_.actor_optimizer.load(in, "actor");
    nets_.q1_optimizer.load(in, "q1");
    nets_.q2_optimizer.load(in, "q2");
    updates_ = in.read_u64();
    load_generator(in, &noise_rng_);
    load_distribution(in, &normal_);
  }

 protected:
  void DoSetup(const AgentContext& context) override {
    const int obs = context.observation_size;
    const int act = context.action_size;
    const int batch = config_.batch_size;
    const MlpSpec actor_spec =
        MlpSpec::uniform(obs, config_.hidden_layers, config_.hidden_units, act, Activation::kRelu, Activation::kTanh);
    const MlpSpec critic_spec = MlpSpec::uniform(obs + act, config_.hidden_layers, config_.hidden_units, 1,
                                                 Activation::kRelu, Activation::kIdentity);
    std::mt19937_64 init_rng = make_generator(context.seed, RandomStream::kNetworkInit);
    nets_.actor = Mlp(actor_spec);
    nets_.q1 = Mlp(critic_spec);
    nets_.q2 = Mlp(critic_spec);
    nets_.actor.initialize(init_rng);
    nets_.q1.initialize(init_rng);
    nets_.q2.initialize(init_rng);
    nets_.actor_target = nets_.actor;
    nets_.q1_target = nets_.q1;
    nets_.q2_target = nets_.q2;
    AdamConfig adam;
    adam.learning_rate = config_.learning_rate;
    nets_.actor_optimizer = Adam(nets_.actor.parameter_count(), adam);
    nets_.q1_optimizer = Adam(nets_.q1.parameter_count(), adam);
    nets_.q2_optimizer = Adam(nets_.q2.parameter_count(), adam);
    scratch_.actor = MlpWorkspace(actor_spec, batch);
    scratch_.actor_target = MlpWorkspace(actor_spec, batch);
    scratch_.actor_single = MlpWorkspace(actor_spec, 1);
    scratch_.q1 = MlpWorkspace(critic_spec, batch);
    scratch_.q2 = MlpWorkspace(critic_spec, batch);
    scratch_.q1_target = MlpWorkspace(critic_spec, batch);
    scratch_.q2_target = MlpWorkspace(critic_spec, batch);
    scratch_.next_action = Matrix::Zero(act, batch);
    scratch_.target = RowVector::Zero(batch);
    noise_rng_ = make_generator(context.seed, RandomStream::kAgentNoise);
  }

 private:
  struct Networks {
    Mlp actor, q1, q2, actor_target, q1_target, q2_target;
    Adam actor_optimizer, q1_optimizer, q2_optimizer;
  };
  struct Scratch {
    MlpWorkspace actor, actor_target, actor_single, q1, q2, q1_target, q2_target;
    Matrix next_action;
    RowVector target;
  };
  Td3Config config_;
  Networks nets_;
  Scratch scratch_;
  std::uint64_t updates_ = 0;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<float> normal_{0.0f, 1.0f};
};

}  // namespace

std::unique_ptr<Agent> make_td3() { return std::make_unique<Td3>(); }

}  // namespace uavbench::rl
