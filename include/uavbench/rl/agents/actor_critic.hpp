#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

#include "uavbench/core/settings.hpp"
#include "uavbench/rl/nn/adam.hpp"
#include "uavbench/rl/agents/agent.hpp"
#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/nn/mlp.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"

// The pieces SAC, DDPG and TD3 share, so that each agent's file holds only
// its algorithm: the network settings, the critics' forward pass and loss,
// the deterministic actor's loss, and one walk over the saved state.
namespace uavbench::rl {

// Network and learning settings of every actor-critic agent; the defaults
// are the paper's Table II, with which it trains its baselines too.
struct NetworkConfig {
  int hidden_layers = 2;
  int hidden_units = 256;
  std::string activation = "relu";
  double learning_rate = 3e-4;  // lambda_Q = lambda_pi = lambda
  double learning_rate_half_life = 0.0;  // ours: updates per halving of every step size; 0: constant
  double gamma = 0.99;          // discount
  double tau = 0.005;           // target smoothing
  int batch_size = 256;
  double bc_weight = 0.0;       // behaviour cloning on demonstrations (BehaviourCloning); 0: off
  bool critic_layer_norm = false;  // ours: the critics' hidden layers normalised (layer_norm.hpp); off: Table II
};

// Declares NetworkConfig's fields on `settings`. The help names the
// agent's networks ("actor and critics") and what Adam steps ("critic and actor").
void declare_network_settings(Settings& settings, NetworkConfig* config, const std::string& networks,
                              const std::string& optimised);

// Actor s -> `actor_outputs` (through `actor_output`) and critic [s; a] -> Q,
// both with the configured hidden layers.
struct NetworkSpecs {
  MlpSpec actor, critic;
};
NetworkSpecs network_specs(const NetworkConfig& config, const AgentContext& context, int actor_outputs,
                           Activation actor_output);
// Adam at the configured learning rate and its decay, and Adam over a
// network's parameters with it.
AdamConfig adam_config(const NetworkConfig& config);
Adam make_optimizer(const NetworkConfig& config, const Mlp& network);

// Twin critics (SAC, TD3): Q_1 and Q_2, the minimum of the two against
// overestimation (Fujimoto et al. 2018).
template <typename T>
using Twin = std::array<T, 2>;

// Q(s, a) of a batch: s and a written straight into the critic's input rows.
void forward_critic(const Mlp& q, MlpWorkspace& workspace, const Matrix& observations, const Matrix& actions);
void forward_critics(const Twin<Mlp>& q, Twin<MlpWorkspace>& workspaces, const Matrix& observations,
                     const Matrix& actions);

// J_Q = sum_i mean 1/2 (Q_i(s, a) - y)² over the given critics, and with
// `gradients` dJ_Q/dQ_i = (Q_i - y) / B back to each critic's parameters.
double critic_loss(Mlp* q, MlpWorkspace* workspaces, int count, const Batch& batch, const RowVector& y,
                   bool gradients);
inline double critic_loss(Twin<Mlp>& q, Twin<MlpWorkspace>& workspaces, const Batch& batch, const RowVector& y,
                          bool gradients) {
  return critic_loss(q.data(), workspaces.data(), 2, batch, y, gradients);
}

// The behaviour-cloning term with the Q-filter (Nair et al. 2018,
// "Overcoming exploration in reinforcement learning with demonstrations",
// eq. 4 with their Q-filter; docs/learners.md, "Demonstrations"), over the
// first k = batch.demonstrations columns only:
//   L_BC = w / k sum_{j<k} 1[Q_1(s_j, a_j) > Q_1(s_j, pi(s_j))] |pi(s_j) - a_j|²
// with pi(s) the deterministic action (DDPG/TD3: mu(s), SAC: tanh of the
// mean). Its gradient dL_BC/dpi = 2 w / k 1[...] (pi - a) flows into the
// actor only; the filter's comparison is a constant of the step.
// Scratch sized once; active() false (w = 0 or no demonstration columns)
// means the caller skips it entirely, so such an update is today's.
struct BehaviourCloning {
  BehaviourCloning() = default;
  BehaviourCloning(const MlpSpec& critic, int action_size, int batch);
  bool active(float weight, const Batch& batch) const { return weight > 0.0f && batch.demonstrations > 0; }
  // L_BC for `pi` (action_size x B); with `gradients`, dL_BC/dpi in
  // action_gradient (zero outside the filtered demonstration columns).
  double loss(const Mlp& q1, const Batch& batch, const Matrix& pi, float weight, bool gradients);
  // The share of `batch`'s demonstration columns the last loss() cloned
  // (UpdateLosses::cloned); 0 when it is not active.
  double cloned_share(float weight, const Batch& batch) const {
    return active(weight, batch) ? static_cast<double>(cloned) / batch.demonstrations : 0.0;
  }

  int cloned = 0;            // demonstration columns the last loss() cloned

  MlpWorkspace q;            // Q_1 of the batch, for a_demo then pi(s)
  RowVector q_demonstrated;  // Q_1(s, a_demo)
  Matrix action_gradient;    // dL_BC/dpi
  Matrix deterministic_action;  // SAC's tanh(mean), action_size x B
};

// J_mu = -mean Q(s, mu(s)) of a deterministic actor (DDPG, TD3), and with
// `gradients` dJ/dQ = -1/B back through the critic to its action input
// (critic untouched), then through the actor to its parameters. With
// `cloning` active (bc_weight > 0 and demonstration columns), plus L_BC
// of BehaviourCloning with pi = mu.
double deterministic_actor_loss(Mlp& actor, MlpWorkspace& actor_workspace, Mlp& q, MlpWorkspace& q_workspace,
                                const Batch& batch, bool gradients, BehaviourCloning* cloning = nullptr,
                                float bc_weight = 0.0f);

// One Adam step per network, and theta_target <- tau theta + (1 - tau) theta_target.
void step(Twin<Adam>& optimizers, Twin<Mlp>& networks);
void polyak_update(Twin<Mlp>& targets, const Twin<Mlp>& networks, float tau);

// An agent's own Gaussian noise, N(0, 1) from its generator; saved whole
// (the distribution caches its second value), so a resumed run draws on.
struct GaussianNoise {
  std::mt19937_64 generator;
  std::normal_distribution<float> normal{0.0f, 1.0f};
  float operator()() { return normal(generator); }
  void fill(Matrix* values) {
    for (Eigen::Index i = 0; i < values->size(); ++i) values->data()[i] = normal(generator);
  }
};

// A network of `spec`, initialised from `rng` (PyTorch's nn.Linear default).
Mlp initialized_network(const MlpSpec& spec, std::mt19937_64& rng);

// A deterministic actor with one critic (DDPG and its kin): the online and
// target networks with their optimisers (saved), and the workspaces of an
// update, sized once for a minibatch (scratch, never saved).
struct DeterministicActorCritic {
  struct Networks {
    Mlp actor, q, actor_target, q_target;
    Adam actor_optimizer, q_optimizer;
  };
  struct Scratch {
    MlpWorkspace actor, q, actor_target, q_target;
    MlpWorkspace actor_single;
    RowVector target;
    BehaviourCloning cloning;
  };
  // Actor first, then critic, from `init_rng`; the targets start as copies.
  static void build(const NetworkSpecs& specs, const AdamConfig& actor_adam, const AdamConfig& critic_adam, int batch,
                    std::mt19937_64& init_rng, Networks* nets, Scratch* scratch);
};

// A deterministic actor's action for one observation (DDPG and its kin):
// a = mu(s), or a = clip(mu(s) + N(0, sigma²), -1, 1) when exploring, with
// sigma = `noise_std` in action units. `workspace` is the actor's for a
// batch of one.
void act_deterministic(const Mlp& actor, MlpWorkspace& workspace, const float* observation, int observation_size,
                       int action_size, float noise_std, GaussianNoise& noise, bool deterministic, float* action);

// An agent's saved state is one list, walked by both directions:
//
//   template <typename Self, typename Visit> void visit_state(Self& self, Visit& visit) {
//     visit(self.nets_.actor, "actor"); ...
//   }
//   save_state: visit_state(*this, StateWriter{out});  load_state: visit_state(*this, StateReader{in});
//
// The name appears in the message when a loaded field does not fit.
struct StateWriter {
  BinaryWriter& out;
  void operator()(const Mlp& network, const char*) const { network.save(out); }
  void operator()(const Adam& optimizer, const char*) const { optimizer.save(out); }
  void operator()(const Vector& vector, const char*) const { out.write_vector(vector); }
  void operator()(const std::uint64_t& count, const char*) const { out.write_u64(count); }
  void operator()(const GaussianNoise& noise, const char*) const;
};

struct StateReader {
  BinaryReader& in;
  void operator()(Mlp& network, const char* name) const { network.load(in, name); }
  void operator()(Adam& optimizer, const char* name) const { optimizer.load(in, name); }
  void operator()(Vector& vector, const char* name) const { in.read_vector(&vector, name); }
  void operator()(std::uint64_t& count, const char*) const { count = in.read_u64(); }
  void operator()(GaussianNoise& noise, const char*) const;
};

// What every actor-critic agent does alike, written once: its minibatch size
// is the network settings' `batch_size`, and save_state and load_state are
// one walk over Derived::visit_state (above) in either direction. Derived
// holds `config_` (a NetworkConfig) and befriends this base.
template <typename Derived>
class ActorCriticAgent : public Agent {
 public:
  int batch_size() const override { return derived().config_.batch_size; }
  void save_state(BinaryWriter& out) const override { Derived::visit_state(derived(), StateWriter{out}); }
  void load_state(BinaryReader& in) override { Derived::visit_state(static_cast<Derived&>(*this), StateReader{in}); }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

// Names of the twin critics in checkpoint messages.
inline constexpr Twin<const char*> kCriticNames = {"q1", "q2"};
inline constexpr Twin<const char*> kTargetCriticNames = {"q1_target", "q2_target"};

}  // namespace uavbench::rl
