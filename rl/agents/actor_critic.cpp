#include "uavbench/rl/agents/actor_critic.hpp"

#include <algorithm>

#include "uavbench/rl/nn/random.hpp"

namespace uavbench::rl {

void declare_network_settings(Settings& s, NetworkConfig* config, const std::string& networks,
                              const std::string& optimised) {
  s.declare("hidden_layers", &config->hidden_layers, "hidden layers of " + networks + " (Table II: 2)", 1, 16);
  s.declare("hidden_units", &config->hidden_units, "units per hidden layer (Table II: 256)", 1, 4096);
  s.declare("activation", &config->activation, "hidden activation (Table II: ReLU)", {"relu", "tanh"});
  s.declare("learning_rate", &config->learning_rate, "Adam step size of " + optimised + " (Table II: 3e-4)", 1e-7,
            1.0);
  s.declare("learning_rate_half_life", &config->learning_rate_half_life,
            "ours: > 0 halves every Adam step size each this many of its steps (steadier late training); "
            "0: constant, the paper's",
            0.0, 1e12);
  s.declare("gamma", &config->gamma, "discount factor (Table II: 0.99)", 0.0, 1.0);
  s.declare("tau", &config->tau, "target smoothing coefficient (Table II: 0.005)", 0.0, 1.0);
  s.declare("batch_size", &config->batch_size, "minibatch size (Table II: 256)", 1, 65536);
  s.declare("bc_weight", &config->bc_weight,
            "weight of behaviour cloning on demonstrations, Q-filtered (Nair et al. 2018); 0: off", 0.0, 1e6);
  s.declare("critic_layer_norm", &config->critic_layer_norm,
            "ours: layer normalisation (no gain or bias) in the critics' hidden layers, before the activation, "
            "which keeps their values bounded where the data is thin (Ball et al. 2023); false: Table II's critics");
}

NetworkSpecs network_specs(const NetworkConfig& config, const AgentContext& context, int actor_outputs,
                           Activation actor_output) {
  const Activation hidden = parse_activation(config.activation);
  const int obs = context.observation_size;
  MlpSpec critic = MlpSpec::uniform(obs + context.action_size, config.hidden_layers, config.hidden_units, 1, hidden,
                                    Activation::kIdentity);
  critic.layer_norm = config.critic_layer_norm;
  return {MlpSpec::uniform(obs, config.hidden_layers, config.hidden_units, actor_outputs, hidden, actor_output),
          critic};
}

AdamConfig adam_config(const NetworkConfig& config) {
  AdamConfig adam;
  adam.learning_rate = config.learning_rate;
  adam.half_life = config.learning_rate_half_life;
  return adam;
}

Adam make_optimizer(const NetworkConfig& config, const Mlp& network) {
  return Adam(network.parameter_count(), adam_config(config));
}

void forward_critic(const Mlp& q, MlpWorkspace& workspace, const Matrix& observations, const Matrix& actions) {
  workspace.input().topRows(observations.rows()) = observations;
  workspace.input().bottomRows(actions.rows()) = actions;
  q.forward(workspace);
}

void forward_critics(const Twin<Mlp>& q, Twin<MlpWorkspace>& workspaces, const Matrix& observations,
                     const Matrix& actions) {
  for (std::size_t i = 0; i < q.size(); ++i) forward_critic(q[i], workspaces[i], observations, actions);
}

double critic_loss(Mlp* q, MlpWorkspace* workspaces, int count, const Batch& batch, const RowVector& y,
                   bool gradients) {
  const float inverse_batch = 1.0f / static_cast<float>(batch.size());
  float squared_errors = 0.0f;
  for (int i = 0; i < count; ++i) {
    forward_critic(q[i], workspaces[i], batch.observations, batch.actions);
    const auto q_i = workspaces[i].output().row(0).array();
    squared_errors += (q_i - y.array()).square().sum();
    if (!gradients) continue;
    workspaces[i].output_gradient().row(0) = ((q_i - y.array()) * inverse_batch).matrix();  // (Q_i - y) / B
    q[i].backward(workspaces[i], BackwardMode::kParameters);
  }
  return 0.5 * inverse_batch * squared_errors;
}

BehaviourCloning::BehaviourCloning(const MlpSpec& critic, int action_size, int batch)
    : q(critic, batch),
      q_demonstrated(RowVector::Zero(batch)),
      action_gradient(Matrix::Zero(action_size, batch)),
      deterministic_action(Matrix::Zero(action_size, batch)) {}

double BehaviourCloning::loss(const Mlp& q1, const Batch& batch, const Matrix& pi, float weight, bool gradients) {
  const int k = batch.demonstrations;
  const float weight_per_column = weight / static_cast<float>(k);
  // The Q-filter: Q_1(s, a_demo) against Q_1(s, pi(s)).
  forward_critic(q1, q, batch.observations, batch.actions);
  q_demonstrated = q.output().row(0);
  forward_critic(q1, q, batch.observations, pi);
  if (gradients) action_gradient.setZero();
  double squared = 0.0;
  cloned = 0;
  for (int j = 0; j < k; ++j) {
    if (!(q_demonstrated(j) > q.output()(0, j))) continue;  // the critic prefers pi(s): no cloning
    ++cloned;
    squared += (pi.col(j) - batch.actions.col(j)).squaredNorm();
    if (gradients) action_gradient.col(j) = 2.0f * weight_per_column * (pi.col(j) - batch.actions.col(j));
  }
  return weight_per_column * squared;
}

double deterministic_actor_loss(Mlp& actor, MlpWorkspace& actor_workspace, Mlp& q, MlpWorkspace& q_workspace,
                                const Batch& batch, bool gradients, BehaviourCloning* cloning, float bc_weight) {
  const float inverse_batch = 1.0f / static_cast<float>(batch.size());
  const int act = static_cast<int>(batch.actions.rows());
  // mu(s), written straight into the critic's input rows.
  actor_workspace.input() = batch.observations;
  actor.forward(actor_workspace);
  forward_critic(q, q_workspace, batch.observations, actor_workspace.output());
  double loss = -inverse_batch * q_workspace.output().row(0).sum();
  const bool clones = cloning != nullptr && cloning->active(bc_weight, batch);
  // + L_BC with pi = mu(s) (BehaviourCloning).
  if (clones) loss += cloning->loss(q, batch, actor_workspace.output(), bc_weight, gradients);
  if (!gradients) return loss;
  q_workspace.output_gradient().setConstant(-inverse_batch);
  q.backward(q_workspace, BackwardMode::kInput);
  actor_workspace.output_gradient() = q_workspace.input_gradient().bottomRows(act);
  if (clones) actor_workspace.output_gradient() += cloning->action_gradient;
  actor.backward(actor_workspace, BackwardMode::kParameters);
  return loss;
}

void step(Twin<Adam>& optimizers, Twin<Mlp>& networks) {
  for (std::size_t i = 0; i < networks.size(); ++i) optimizers[i].step(networks[i].parameters(), networks[i].gradients());
}

void polyak_update(Twin<Mlp>& targets, const Twin<Mlp>& networks, float tau) {
  for (std::size_t i = 0; i < networks.size(); ++i) targets[i].polyak_update(networks[i], tau);
}

Mlp initialized_network(const MlpSpec& spec, std::mt19937_64& rng) {
  Mlp network(spec);
  network.initialize(rng);
  return network;
}

void StateWriter::operator()(const GaussianNoise& noise, const char*) const {
  save_generator(out, noise.generator);
  save_distribution(out, noise.normal);
}

void StateReader::operator()(GaussianNoise& noise, const char*) const {
  load_generator(in, &noise.generator);
  load_distribution(in, &noise.normal);
}

void DeterministicActorCritic::build(const NetworkSpecs& specs, const AdamConfig& actor_adam,
                                     const AdamConfig& critic_adam, int batch, std::mt19937_64& init_rng,
                                     Networks* nets, Scratch* scratch) {
  nets->actor = initialized_network(specs.actor, init_rng);
  nets->q = initialized_network(specs.critic, init_rng);
  nets->actor_target = nets->actor;
  nets->q_target = nets->q;
  nets->actor_optimizer = Adam(nets->actor.parameter_count(), actor_adam);
  nets->q_optimizer = Adam(nets->q.parameter_count(), critic_adam);
  scratch->actor = MlpWorkspace(specs.actor, batch);
  scratch->q = MlpWorkspace(specs.critic, batch);
  scratch->actor_target = MlpWorkspace(specs.actor, batch);
  scratch->q_target = MlpWorkspace(specs.critic, batch);
  scratch->actor_single = MlpWorkspace(specs.actor, 1);
  scratch->target = RowVector::Zero(batch);
  scratch->cloning = BehaviourCloning(specs.critic, specs.actor.output_size(), batch);
}

void act_deterministic(const Mlp& actor, MlpWorkspace& workspace, const float* observation, int observation_size,
                       int action_size, float noise_std, GaussianNoise& noise, bool deterministic, float* action) {
  workspace.input() = Eigen::Map<const Matrix>(observation, observation_size, 1);
  actor.forward(workspace);
  for (int j = 0; j < action_size; ++j) {
    const float mu = workspace.output()(j, 0);
    action[j] = deterministic ? mu : std::clamp(mu + noise_std * noise(), -1.0f, 1.0f);
  }
}

}  // namespace uavbench::rl
