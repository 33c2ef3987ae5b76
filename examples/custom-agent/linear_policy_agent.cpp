// linear-dpg: an agent registered from outside the uavbench tree. This file
// is the whole method; CMakeLists.txt links it with uavbench::cli_main, which
// makes the program a full `uavbench` (train, eval, suite, report, ...) that
// also knows `linear-dpg`.
#include <algorithm>
#include <memory>
#include <random>
#include <string>

#include "uavbench/rl/agents/actor_critic.hpp"
#include "uavbench/rl/nn/adam.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/nn/mlp.hpp"
#include "uavbench/rl/nn/random.hpp"

namespace {

using namespace uavbench::rl;

struct LinearDpgConfig {
  int critic_hidden_layers = 2;
  int critic_hidden_units = 64;
  double actor_learning_rate = 1e-3;   // a linear policy takes larger steps than a deep one
  double critic_learning_rate = 3e-4;  // Table II's
  double gamma = 0.99;
  double tau = 0.005;
  int batch_size = 64;
  double exploration_noise = 0.2;  // std of the Gaussian action noise, in [-1, 1] units
};

// Deterministic policy gradient (Silver et al. 2014) with a linear policy,
// mu(s) = tanh(W s + b), and an MLP critic, with DDPG's target networks
// (Lillicrap et al. 2016): how far a policy with one weight per observation
// goes where SAC and DDPG use two 256-unit layers. The policy's weights, a
// 1 x 8 row for the UAV, can be read off policy.bin.
//
// update() is, for a minibatch (s, a, r, s', d):
//   1. target          y = r + gamma (1 - d) Q_target(s', mu_target(s'))
//   2. critic loss     J_Q = mean 1/2 (Q(s, a) - y)²
//   3. actor loss      J_mu = -mean Q(s, mu(s))
//   4. Polyak          target <- tau online + (1 - tau) target, for critic and actor
class LinearDpg : public Agent {
 public:
  LinearDpg() {
    auto& s = settings_;  // defaults are LinearDpgConfig's initialisers
    s.declare("critic_hidden_layers", &config_.critic_hidden_layers, "hidden layers of the critic", 1, 16);
    s.declare("critic_hidden_units", &config_.critic_hidden_units, "units per hidden layer of the critic", 1, 4096);
    s.declare("actor_learning_rate", &config_.actor_learning_rate, "Adam step size of the linear policy", 1e-7, 1.0);
    s.declare("critic_learning_rate", &config_.critic_learning_rate, "Adam step size of the critic", 1e-7, 1.0);
    s.declare("gamma", &config_.gamma, "discount factor", 0.0, 1.0);
    s.declare("tau", &config_.tau, "target smoothing coefficient", 0.0, 1.0);
    s.declare("batch_size", &config_.batch_size, "minibatch size", 1, 65536);
    s.declare("exploration_noise", &config_.exploration_noise,
              "std of the Gaussian exploration noise on the [-1, 1] action; more explores more, lands less", 0.0, 10.0);
  }

  void act(const float* observation, bool deterministic, float* action) override {
    // a = clip(mu(s) + N(0, sigma²), -1, 1) when exploring, as DDPG acts.
    act_deterministic(nets_.actor, scratch_.actor_single, observation, context().observation_size,
                      context().action_size, static_cast<float>(config_.exploration_noise), noise_, deterministic,
                      action);
  }


  UpdateLosses update(const Batch& batch) override {
    const int obs = context().observation_size;
    const int act = context().action_size;
    const float inverse_batch = 1.0f / static_cast<float>(batch.size());
    const float gamma = static_cast<float>(config_.gamma);
    auto& s = scratch_;
    UpdateLosses losses;

    // 1. Target y = r + gamma (1 - d) Q_target(s', mu_target(s')), a' written
    //    straight into the target critic's input rows.
    s.actor_target.input() = batch.next_observations;
    nets_.actor_target.forward(s.actor_target);
    s.q_target.input().topRows(obs) = batch.next_observations;
    s.q_target.input().bottomRows(act) = s.actor_target.output();
    nets_.q_target.forward(s.q_target);
    s.target = (batch.rewards.array() + gamma * (1.0f - batch.dones.array()) * s.q_target.output().row(0).array())
                   .matrix();

    // 2. Critic J_Q = mean 1/2 (Q - y)², dJ_Q/dQ = (Q - y) / B.
    s.q.input().topRows(obs) = batch.observations;
    s.q.input().bottomRows(act) = batch.actions;
    nets_.q.forward(s.q);
    const auto q = s.q.output().row(0).array();
    const auto y = s.target.array();
    losses.critic = 0.5 * inverse_batch * (q - y).square().sum();
    s.q.output_gradient().row(0) = ((q - y) * inverse_batch).matrix();
    nets_.q.backward(s.q, BackwardMode::kParameters);
    nets_.q_optimizer.step(nets_.q.parameters(), nets_.q.gradients());

    // 3. Actor J_mu = -mean Q(s, mu(s)) through the updated critic:
    //    dJ/dQ = -1/B, back to the critic's action input, then into W and b.
    s.actor.input() = batch.observations;
    nets_.actor.forward(s.actor);
    s.q.input().bottomRows(act) = s.actor.output();
    nets_.q.forward(s.q);
    losses.actor = -inverse_batch * s.q.output().row(0).sum();
    s.q.output_gradient().setConstant(-inverse_batch);
    nets_.q.backward(s.q, BackwardMode::kInput);
    s.actor.output_gradient() = s.q.input_gradient().bottomRows(act);
    nets_.actor.backward(s.actor, BackwardMode::kParameters);
    nets_.actor_optimizer.step(nets_.actor.parameters(), nets_.actor.gradients());

    // 4. Polyak averaging of both targets.
    const float tau = static_cast<float>(config_.tau);
    nets_.q_target.polyak_update(nets_.q, tau);
    nets_.actor_target.polyak_update(nets_.actor, tau);
    return losses;
  }

  int batch_size() const override { return config_.batch_size; }

  void save_state(BinaryWriter& out) const override {
    nets_.actor.save(out);
    nets_.q.save(out);
    nets_.actor_target.save(out);
    nets_.q_target.save(out);
    nets_.actor_optimizer.save(out);
    nets_.q_optimizer.save(out);
    save_generator(out, noise_.generator);
    save_distribution(out, noise_.normal);
  }

  void load_state(BinaryReader& in) override {
    nets_.actor.load(in, "actor");
    nets_.q.load(in, "q");
    nets_.actor_target.load(in, "actor_target");
    nets_.q_target.load(in, "q_target");
    nets_.actor_optimizer.load(in, "actor");
    nets_.q_optimizer.load(in, "q");
    load_generator(in, &noise_.generator);
    load_distribution(in, &noise_.normal);
  }

 protected:
  void DoSetup(const AgentContext& context) override {
    const int obs = context.observation_size;
    const int act = context.action_size;
    const int batch = config_.batch_size;
    // No hidden layer: one dense layer with a tanh output is the linear policy.
    const MlpSpec actor_spec{{obs, act}, Activation::kRelu, Activation::kTanh};
    const MlpSpec critic_spec = MlpSpec::uniform(obs + act, config_.critic_hidden_layers, config_.critic_hidden_units,
                                                 1, Activation::kRelu, Activation::kIdentity);

    std::mt19937_64 init_rng = make_generator(context.seed, RandomStream::kNetworkInit);
    AdamConfig actor_adam;
    actor_adam.learning_rate = config_.actor_learning_rate;
    AdamConfig critic_adam;
    critic_adam.learning_rate = config_.critic_learning_rate;
    // DDPG's networks with a linear actor: online and target copies, their
    // optimisers, and the update's workspaces, from uavbench's rl room.
    DeterministicActorCritic::build({actor_spec, critic_spec}, actor_adam, critic_adam, batch, init_rng, &nets_,
                                    &scratch_);
    noise_.generator = make_generator(context.seed, RandomStream::kAgentNoise);
  }

 private:
  // Saved: everything learned. Scratch: per-update buffers, sized once.
  DeterministicActorCritic::Networks nets_;
  DeterministicActorCritic::Scratch scratch_;
  LinearDpgConfig config_;
  GaussianNoise noise_;  // exploration
};

// One entry, added to the agent registry before main() runs.
const AgentRegistration linear_dpg{{
    "linear-dpg",
    "deterministic policy gradient with a linear tanh policy and an MLP critic (Silver et al. 2014)",
    [] { return std::make_unique<LinearDpg>(); },
}};

}  // namespace
