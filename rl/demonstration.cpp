#include "uavbench/rl/demonstration.hpp"

#include <algorithm>
#include <cmath>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

DemonstrationSource parse_demonstration_source(const std::string& spec) {
  DemonstrationSource source;
  source.spec = spec;
  const std::string prefix = "planner:";
  if (spec.empty()) throw InputError("--demonstrations: empty (give planner:NAME[:SECONDS] or a path CSV)");
  if (spec.rfind(prefix, 0) != 0) {
    source.file = spec;
    return source;
  }
  const std::string rest = spec.substr(prefix.size());
  const std::size_t colon = rest.find(':');
  source.planner = rest.substr(0, colon);
  if (source.planner.empty()) throw InputError("--demonstrations " + spec + ": no planner name after 'planner:'");
  source.seconds = kDefaultDemonstrationSeconds;
  if (colon != std::string::npos) {
    const std::string seconds = rest.substr(colon + 1);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(seconds, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != seconds.size() || !std::isfinite(value) || value <= 0.0 || value > 1e6) {
      throw InputError("--demonstrations " + spec + ": SECONDS must be a number in (0, 1e6], got '" + seconds + "'");
    }
    source.seconds = value;
  }
  return source;
}

Demonstration replay_demonstration(const DemonstrationSource& source, const Path& path, UavEnvironment& environment,
                                   const ActionScaling& scaling) {
  if (path.empty()) throw InputError("demonstration " + source.spec + ": the path has no states");
  Demonstration demo;
  demo.source = source;
  const std::vector<double> torques = path.torques();
  // The nominal goal: reset with any seed gives it on a fixed scene; the
  // path's own first state replaces the drawn start.
  environment.reset(0);
  const Goal goal = environment.goal();
  UavState state = environment.reset_to(path.samples.front().state, goal);
  demo.episode.goal = goal;
  demo.episode.states.push_back(state);
  demo.episode_return = environment.start_reward();
  demo.collided = environment.collision_world().collides(state);
  // Flown until the scene ends the episode: a path that stops early is
  // continued at zero torque, as a rollout does; one that goes on past a
  // terminal state is cut there.
  for (std::size_t t = 0;; ++t) {
    const double tau = t < torques.size() ? torques[t] : 0.0;
    // Flown with the path's own torque, so that the flight is the rollout of
    // that torque sequence to the bit; stored as the agent's float action.
    const float action = static_cast<float>(std::clamp((tau - scaling.bias) / scaling.scale, -1.0, 1.0));
    const StepResult step = environment.step(tau);
    demo.episode.actions.push_back(action);
    demo.episode.states.push_back(step.state);
    demo.episode_return += step.reward;
    demo.collided = demo.collided || step.collision;
    if (step.done) {
      demo.landed = step.success;
      break;
    }
  }
  demo.steps = demo.episode.transitions();
  return demo;
}

}  // namespace uavbench::rl
