// Gradient updates per second of SAC, TD3 and DDPG (2 x 256 ReLU, batch
// 256; Table II) at the sizes of every problem the learners train on: the
// UAV scene's and each MuJoCo task's, with and without a velocity goal.
// Each update is measured next to the bare matrix products it performs (the
// roofline of this design), on 1 and 2 math threads; plus one MLP pass, a
// 256³ product and environment steps per second. Run with
// --benchmark_repetitions=5 and compare medians (CPU time on a shared
// machine); docs/learners.md and docs/mujoco.md ("Speed") have the figures.
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "uavbench/env/scene_file.hpp"
#include "uavbench/env/uav_environment.hpp"
#include "uavbench/env/uav_state.hpp"
#include "uavbench/mujoco/locomotion_task.hpp"
#include "uavbench/mujoco/mujoco_environment.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/nn/math_backend.hpp"
#include "uavbench/rl/nn/mlp.hpp"
#include "uavbench/rl/replay/replay_buffer.hpp"

namespace uavbench::rl {
namespace {

constexpr int kBatch = 256;
constexpr int kHidden = 256;
// The UAV scene's sizes, for the benchmarks that measure only at those.
constexpr int kUavObservation = static_cast<int>(kObservationSize);
constexpr int kUavAction = static_cast<int>(kActionSize);

// A problem the learners train on. Its (observation, action) sizes shape
// every matrix of an update; they are read from the environments, so that
// the benchmark follows a change of observation.
struct Problem {
  std::string name;
  std::vector<std::string> tasks;  // MuJoCo tasks of these sizes; none: the UAV scene
  bool velocity_goal = false;      // + 1 observation, the target velocity (mujoco/velocity_goal.hpp)
};

// Walker2d and HalfCheetah share their sizes, so they are measured once.
const std::vector<Problem>& problems() {
  static const std::vector<Problem> list = {
      {"uav", {}, false},
      {"hopper", {"hopper"}, false},
      {"hopper_velocity", {"hopper"}, true},
      {"walker2d_halfcheetah", {"walker2d", "halfcheetah"}, false},
      {"walker2d_halfcheetah_velocity", {"walker2d", "halfcheetah"}, true},
      {"ant", {"ant"}, false},
      {"ant_velocity", {"ant"}, true},
  };
  return list;
}

struct Sizes {
  int observation = 0;
  int action = 0;
};

// The sizes of `problem`, shown as counters; nothing (the benchmark skipped)
// when the tasks listed together disagree.
std::optional<Sizes> problem_sizes(const Problem& problem, benchmark::State& state) {
  std::optional<Sizes> sizes;
  if (problem.tasks.empty()) sizes = Sizes{kUavObservation, kUavAction};
  for (const std::string& task : problem.tasks) {
    const mujoco::MujocoEnvironment environment(mujoco::find_locomotion_task(task));
    const Sizes these{environment.observation_size() + (problem.velocity_goal ? 1 : 0), environment.action_size()};
    if (sizes && (these.observation != sizes->observation || these.action != sizes->action)) {
      state.SkipWithError((problem.name + ": the tasks no longer share their sizes; list them apart").c_str());
      return std::nullopt;
    }
    sizes = these;
  }
  state.counters["observation"] = sizes->observation;
  state.counters["action"] = sizes->action;
  return sizes;
}

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<float> normal(0.0f, 0.5f);
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

Batch random_batch(const Sizes& sizes) {
  std::mt19937_64 rng(1);
  Batch batch(sizes.observation, sizes.action, kBatch);
  batch.observations = random_matrix(sizes.observation, kBatch, rng);
  batch.next_observations = random_matrix(sizes.observation, kBatch, rng);
  batch.actions = random_matrix(sizes.action, kBatch, rng);
  for (Eigen::Index i = 0; i < batch.actions.size(); ++i) batch.actions.data()[i] = std::tanh(batch.actions.data()[i]);
  batch.rewards = random_matrix(1, kBatch, rng);
  return batch;
}

// One registered agent's update() with its default settings.
void update(benchmark::State& state, const std::string& agent_name, const Problem& problem) {
  const std::optional<Sizes> sizes = problem_sizes(problem, state);
  if (!sizes) return;
  set_math_threads(static_cast<int>(state.range(0)));
  auto agent = AgentRegistry::instance().find(agent_name).make();
  agent->setup({sizes->observation, sizes->action, 1});
  const Batch batch = random_batch(*sizes);
  for (int i = 0; i < 3; ++i) agent->update(batch);
  for (auto _ : state) benchmark::DoNotOptimize(agent->update(batch));
  state.counters["updates/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The matrix products of one network's forward and backward passes, with
// the shapes and transposes of dense_layer.cpp and nothing else.
class BareNetwork {
 public:
  BareNetwork(std::vector<int> sizes, std::mt19937_64& rng) : sizes_(std::move(sizes)) {
    for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
      weights_.push_back(random_matrix(sizes_[l + 1], sizes_[l], rng));
      weight_gradients_.push_back(Matrix::Zero(sizes_[l + 1], sizes_[l]));
    }
    for (int size : sizes_) {
      outputs_.push_back(random_matrix(size, kBatch, rng));
      gradients_.push_back(random_matrix(size, kBatch, rng));
    }
  }
  void forward() {
    for (std::size_t l = 0; l < weights_.size(); ++l) outputs_[l + 1].noalias() = weights_[l] * outputs_[l];
  }
  void backward(bool parameters, bool input) {
    for (std::size_t l = weights_.size(); l-- > 0;) {
      if (parameters) weight_gradients_[l].noalias() = gradients_[l + 1] * outputs_[l].transpose();
      if (l > 0 || input) gradients_[l].noalias() = weights_[l].transpose() * gradients_[l + 1];
    }
  }
  double forward_flops() const {
    double total = 0.0;
    for (std::size_t l = 0; l < weights_.size(); ++l) total += 2.0 * sizes_[l] * sizes_[l + 1] * kBatch;
    return total;
  }
  double backward_flops(bool parameters, bool input) const {
    double total = 0.0;
    for (std::size_t l = 0; l < weights_.size(); ++l) {
      const double product = 2.0 * sizes_[l] * sizes_[l + 1] * kBatch;
      total += (parameters ? product : 0.0) + ((l > 0 || input) ? product : 0.0);
    }
    return total;
  }

 private:
  std::vector<int> sizes_;
  std::vector<Matrix> weights_, weight_gradients_, outputs_, gradients_;
};

std::vector<int> layer_sizes(int input, int output) { return {input, kHidden, kHidden, output}; }

// SAC (sac.cpp): soft target = actor + 2 target critics forward; critic loss
// = 2 critics forward + parameter backward; actor loss = actor + 2 critics
// forward, 2 critics input backward, actor parameter backward.
void sac_bare_products(benchmark::State& state, const Problem& problem) {
  const std::optional<Sizes> sizes = problem_sizes(problem, state);
  if (!sizes) return;
  const int critic_input = sizes->observation + sizes->action;
  set_math_threads(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(2);
  BareNetwork actor(layer_sizes(sizes->observation, 2 * sizes->action), rng);
  BareNetwork q1(layer_sizes(critic_input, 1), rng), q2(layer_sizes(critic_input, 1), rng);
  BareNetwork q1_target(layer_sizes(critic_input, 1), rng), q2_target(layer_sizes(critic_input, 1), rng);
  for (auto _ : state) {
    actor.forward();
    q1_target.forward();
    q2_target.forward();
    q1.forward();
    q1.backward(true, false);
    q2.forward();
    q2.backward(true, false);
    actor.forward();
    q1.forward();
    q2.forward();
    q1.backward(false, true);
    q2.backward(false, true);
    actor.backward(true, false);
    benchmark::ClobberMemory();
  }
  const double flops = 2 * actor.forward_flops() + actor.backward_flops(true, false) + 6 * q1.forward_flops() +
                       2 * q1.backward_flops(true, false) + 2 * q1.backward_flops(false, true);
  state.counters["GFLOP/update"] = flops / 1e9;
  state.counters["updates/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// TD3 (td3.cpp): every update, target = target actor + 2 target critics
// forward and critic loss = 2 critics forward + parameter backward; every
// policy_delay-th update also actor loss = actor + critic 1 forward, its
// input backward, actor parameter backward. An iteration is one update, so
// the rate averages over the delay as training does.
void td3_bare_products(benchmark::State& state, const Problem& problem) {
  const std::optional<Sizes> sizes = problem_sizes(problem, state);
  if (!sizes) return;
  const int critic_input = sizes->observation + sizes->action;
  const int policy_delay = std::stoi(AgentRegistry::instance().find("td3").make()->settings().get("policy_delay"));
  set_math_threads(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(6);
  BareNetwork actor(layer_sizes(sizes->observation, sizes->action), rng);
  BareNetwork actor_target(layer_sizes(sizes->observation, sizes->action), rng);
  BareNetwork q1(layer_sizes(critic_input, 1), rng), q2(layer_sizes(critic_input, 1), rng);
  BareNetwork q1_target(layer_sizes(critic_input, 1), rng), q2_target(layer_sizes(critic_input, 1), rng);
  long updates = 0;
  for (auto _ : state) {
    actor_target.forward();
    q1_target.forward();
    q2_target.forward();
    q1.forward();
    q1.backward(true, false);
    q2.forward();
    q2.backward(true, false);
    if (++updates % policy_delay == 0) {
      actor.forward();
      q1.forward();
      q1.backward(false, true);
      actor.backward(true, false);
    }
    benchmark::ClobberMemory();
  }
  state.counters["policy_delay"] = policy_delay;
  state.counters["updates/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// DDPG (ddpg.cpp): target = target actor + target critic forward; critic
// loss = critic forward + parameter backward; actor loss = actor + critic
// forward, critic input backward, actor parameter backward.
void ddpg_bare_products(benchmark::State& state, const Problem& problem) {
  const std::optional<Sizes> sizes = problem_sizes(problem, state);
  if (!sizes) return;
  const int critic_input = sizes->observation + sizes->action;
  set_math_threads(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(3);
  BareNetwork actor(layer_sizes(sizes->observation, sizes->action), rng);
  BareNetwork actor_target(layer_sizes(sizes->observation, sizes->action), rng);
  BareNetwork q(layer_sizes(critic_input, 1), rng), q_target(layer_sizes(critic_input, 1), rng);
  for (auto _ : state) {
    actor_target.forward();
    q_target.forward();
    q.forward();
    q.backward(true, false);
    actor.forward();
    q.forward();
    q.backward(false, true);
    actor.backward(true, false);
    benchmark::ClobberMemory();
  }
  state.counters["updates/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Per problem, each agent's update right before its bare products, so that
// the two of a ratio are measured minutes apart at most on a busy machine.
bool register_update_benchmarks() {
  using BareProducts = void (*)(benchmark::State&, const Problem&);
  const std::vector<std::pair<std::string, BareProducts>> agents = {
      {"sac", sac_bare_products}, {"td3", td3_bare_products}, {"ddpg", ddpg_bare_products}};
  for (const Problem& problem : problems()) {
    for (const auto& [agent, bare_products] : agents) {
      const auto configure = [](benchmark::internal::Benchmark* b) {
        b->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
      };
      configure(benchmark::RegisterBenchmark((agent + "_update/" + problem.name).c_str(), update, agent, problem));
      configure(benchmark::RegisterBenchmark((agent + "_bare_products/" + problem.name).c_str(), bare_products, problem));
    }
  }
  return true;
}
[[maybe_unused]] const bool kUpdateBenchmarksRegistered = register_update_benchmarks();

// One 2 x 256 MLP forward + parameter backward at batch 256 (the table of
// docs/learners.md, "Math backend").
void mlp_forward_backward(benchmark::State& state) {
  set_math_threads(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(4);
  Mlp net(MlpSpec::uniform(kUavObservation + kUavAction, 2, kHidden, 1, Activation::kRelu, Activation::kIdentity));
  net.initialize(rng);
  MlpWorkspace ws(net.spec(), kBatch);
  ws.input() = random_matrix(kUavObservation + kUavAction, kBatch, rng);
  for (auto _ : state) {
    net.forward(ws);
    ws.output_gradient().setOnes();
    net.backward(ws, BackwardMode::kParameters);
    benchmark::ClobberMemory();
  }
}

// 256 x 256 x 256 float product: the GFLOP/s the updates are made of.
void gemm_256(benchmark::State& state) {
  set_math_threads(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(5);
  const Matrix a = random_matrix(256, 256, rng), b = random_matrix(256, 256, rng);
  Matrix c(256, 256);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::ClobberMemory();
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * 256 * 256 * 256 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate,
                         benchmark::Counter::kIs1000);
  state.counters["GFLOP/s"].value /= 1e9;
}

// Environment steps per second (FCL collision check included).
void environment_step(benchmark::State& state, const std::string& scene_name) {
  UavEnvironment env(load_scene(scene_name));
  env.reset(0);
  double tau = 0.1;
  for (auto _ : state) {
    const StepResult r = env.step(tau);
    if (r.done) env.reset(0);
    tau = -tau;
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(mlp_forward_backward)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(gemm_256)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_CAPTURE(environment_step, env1, std::string("env1"))->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(environment_step, env2, std::string("env2"))->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace uavbench::rl
