#include "uavbench/env/replay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/uav_environment.hpp"

namespace uavbench {

Flight fly(const Scene& scene, const UavState& start, const Goal& goal, const std::vector<double>& torques) {
  UavEnvironment env(scene);
  env.reset_to(start, goal);
  const CollisionWorld& world = env.collision_world();

  Flight flight;
  flight.min_clearance = std::numeric_limits<double>::infinity();
  auto record = [&](const UavState& s, double reward, bool landed, bool collision) {
    flight.path.samples.push_back({flight.steps * scene.kinematics.dt, s, 0.0});
    flight.rewards.push_back(reward);
    flight.in_landing.push_back(landed);
    flight.collision.push_back(collision);
    flight.total_return += reward;
    flight.collision_steps += collision ? 1 : 0;
    flight.min_clearance = std::min(flight.min_clearance, world.clearance(s));
  };

  record(start, env.start_reward(), env.success(start, goal), world.collides(start));
  // A start that is already terminal is an episode of one state.
  bool done = env.done(start, goal);
  while (!done) {
    const double tau = flight.steps < static_cast<int>(torques.size()) ? torques[flight.steps] : 0.0;
    const double applied = std::clamp(tau, scene.kinematics.tau_min, scene.kinematics.tau_max);
    flight.path.samples.back().tau = applied;
    const StepResult step = env.step(applied);
    ++flight.steps;
    record(step.state, step.reward, step.success, step.collision);
    done = step.done;
  }
  flight.success = flight.in_landing.back();
  flight.collided = flight.collision_steps > 0;
  return flight;
}

Flight fly(const Scene& scene, const std::vector<double>& torques) {
  return fly(scene, scene.start.nominal(), scene.goal.nominal(), torques);
}

Flight replay(const Scene& scene, const Path& path) {
  if (path.empty()) return fly(scene, {});
  return fly(scene, path.samples.front().state, scene.goal.nominal(), path.torques());
}

void check_path_for_scene(const Path& path, const Scene& scene, const std::string& origin) {
  check_path_sampling(path, scene.kinematics.dt, origin);
  if (path.empty()) return;
  const UavState& first = path.samples.front().state;
  const StartSpec& start = scene.start;
  const std::pair<const char*, std::pair<double, Range>> fields[] = {
      {"x", {first.x, start.x}},       {"y", {first.y, start.y}},
      {"z", {first.z, start.z}},       {"psi", {first.psi, start.psi}},
      {"psi_dot", {first.psi_dot, start.psi_dot}}};
  for (const auto& [name, value_and_range] : fields) {
    const auto& [value, range] = value_and_range;
    if (!range.contains_to_rounding(value)) {
      throw InputError(origin + ": starts at " + name + " = " + format_double(value) + ", outside the start range [" +
                       format_double(range.lo) + ", " + format_double(range.hi) + "] of scene '" + scene.name +
                       "' (a path is flown from the scene's start)");
    }
  }
}

double max_state_difference(const Path& a, const Path& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto sa = a.samples[i].state.to_array();
    const auto sb = b.samples[i].state.to_array();
    for (std::size_t k = 0; k < sa.size(); ++k) worst = std::max(worst, std::abs(sa[k] - sb[k]));
  }
  return worst;
}

}  // namespace uavbench
