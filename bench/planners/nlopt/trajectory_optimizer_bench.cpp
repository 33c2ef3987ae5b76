// Speed of the NLopt trajectory optimiser: one evaluation of the shooting
// problem (what every NLopt iteration pays) and whole plans on env2/env2b,
// with time to first solution and the replayed return as counters.
#include <benchmark/benchmark.h>

#include <random>

#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/planners/planner_registry.hpp"
#include "uavbench/planners/shooting_problem.hpp"

namespace uavbench {
namespace {

ShootingProblem env2b_problem(int knots) {
  static const Scene scene = load_scene("env2b");
  ShootingProblem::Options options;
  options.landing_step = 142;
  options.knots = knots;
  return ShootingProblem(scene, scene.start.nominal(), scene.goal.nominal(), options);
}

std::vector<double> random_decision(int n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-0.05, 0.05);
  std::vector<double> u(n);
  for (double& v : u) v = unit(rng);
  return u;
}

// Cost and its adjoint gradient; the decision vector changes every time so
// that the cached forward pass is not reused.
void BM_ShootingCostGradient(benchmark::State& state) {
  ShootingProblem problem = env2b_problem(static_cast<int>(state.range(0)));
  std::vector<double> u = random_decision(problem.variables());
  std::vector<double> gradient(problem.variables());
  for (auto _ : state) {
    u[0] = -u[0];
    benchmark::DoNotOptimize(problem.cost(u.data(), gradient.data()));
  }
}
BENCHMARK(BM_ShootingCostGradient)->Arg(0)->Arg(40)->Arg(20);

// All 20 constraints of env2b (16 obstacles + 4 landing) and their Jacobian:
// one adjoint sweep per constraint.
void BM_ShootingConstraintJacobian(benchmark::State& state) {
  ShootingProblem problem = env2b_problem(static_cast<int>(state.range(0)));
  std::vector<double> u = random_decision(problem.variables());
  std::vector<double> values(problem.constraints());
  std::vector<double> jacobian(problem.constraints() * problem.variables());
  for (auto _ : state) {
    u[0] = -u[0];
    problem.evaluate_constraints(u.data(), values.data(), jacobian.data());
    benchmark::DoNotOptimize(jacobian.data());
  }
}
BENCHMARK(BM_ShootingConstraintJacobian)->Arg(0)->Arg(40)->Arg(20);

// A whole plan at the default settings and a 10 s limit: the wall time is
// time to convergence (all restarts and the refinement, or the limit).
void BM_Plan(benchmark::State& state, const std::string& planner_name, const std::string& scene_name) {
  const Scene scene = load_scene(scene_name);
  double first_solution = 0.0, total_return = 0.0, landed = 0.0;
  for (auto _ : state) {
    std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(planner_name).make();
    const PlanResult result = planner->plan(scene, PlanBudget{10.0}, 0);
    const Flight flight = replay(scene, result.path);
    first_solution = result.time_to_first_solution_s;
    total_return = flight.total_return;
    landed = flight.success && !flight.collided ? 1.0 : 0.0;
  }
  state.counters["first_solution_s"] = first_solution;
  state.counters["return"] = total_return;
  state.counters["solved"] = landed;
}
BENCHMARK_CAPTURE(BM_Plan, slsqp_env2, "nlopt-slsqp", "env2")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, mma_env2, "nlopt-mma", "env2")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, cobyla_env2, "nlopt-cobyla", "env2")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, slsqp_env2b, "nlopt-slsqp", "env2b")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, mma_env2b, "nlopt-mma", "env2b")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, cobyla_env2b, "nlopt-cobyla", "env2b")->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavbench
