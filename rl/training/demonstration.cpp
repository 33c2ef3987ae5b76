#include "uavbench/rl/training/demonstration.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

namespace {

double parse_seconds(const std::string& spec, const std::string& seconds) {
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
  return value;
}

}  // namespace

DemonstrationSource parse_demonstration_source(const std::string& spec) {
  DemonstrationSource source;
  source.spec = spec;
  const std::string prefix = "planner:";
  if (spec.empty()) {
    throw InputError("--demonstrations: empty (give planner:NAME[:SECONDS][:KEY=VALUE]..., library:DIR or a path CSV)");
  }
  const std::string dagger = "dagger:";
  if (spec.rfind(dagger, 0) == 0) {
    source.teacher = spec.substr(dagger.size());
    if (source.teacher.empty()) throw InputError("--demonstrations " + spec + ": no teacher after 'dagger:'");
    return source;
  }
  const std::string library = "library:";
  if (spec.rfind(library, 0) == 0) {
    source.library = spec.substr(library.size());
    // A last field of digits alone is N; a directory named so needs a './' before it.
    if (const std::size_t colon = source.library.rfind(':'); colon != std::string::npos) {
      const std::string count = source.library.substr(colon + 1);
      if (!count.empty() && count.size() < 10 && std::all_of(count.begin(), count.end(), ::isdigit)) {
        source.library_entries = std::stoi(count);
        if (source.library_entries <= 0) throw InputError("--demonstrations " + spec + ": N must be at least 1");
        source.library.resize(colon);
      }
    }
    if (source.library.empty()) throw InputError("--demonstrations " + spec + ": no directory after 'library:'");
    return source;
  }
  if (spec.rfind(prefix, 0) != 0) {
    source.file = spec;
    return source;
  }
  // NAME, then fields separated by ':': SECONDS first if at all, then settings.
  std::vector<std::string> fields;
  const std::string rest = spec.substr(prefix.size());
  for (std::size_t begin = 0;;) {
    const std::size_t colon = rest.find(':', begin);
    fields.push_back(rest.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin));
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  source.planner = fields.front();
  if (source.planner.empty()) throw InputError("--demonstrations " + spec + ": no planner name after 'planner:'");
  source.seconds = kDefaultDemonstrationSeconds;
  for (std::size_t i = 1; i < fields.size(); ++i) {
    const std::string& field = fields[i];
    const std::size_t equals = field.find('=');
    if (equals == std::string::npos) {
      if (i != 1) {
        throw InputError("--demonstrations " + spec + ": '" + field +
                         "' is not KEY=VALUE (SECONDS may come only right after the planner's name)");
      }
      source.seconds = parse_seconds(spec, field);
      continue;
    }
    if (equals == 0) throw InputError("--demonstrations " + spec + ": '" + field + "' has no setting name before '='");
    source.planner_settings.emplace_back(field.substr(0, equals), field.substr(equals + 1));
  }
  return source;
}

Demonstration replay_demonstration(const DemonstrationSource& source, const Path& path, UavEnvironment& environment,
                                   const ActionScaling& scaling, const std::optional<Goal>& goal_given) {
  if (path.empty()) throw InputError("demonstration " + source.spec + ": the path has no states");
  Demonstration demo;
  demo.source = source;
  const std::vector<double> torques = path.torques();
  // The nominal goal, the one a planner plans to (on a randomised scene a
  // reset would draw another), unless the path answers a query of its own;
  // the path's own first state is the start.
  const Goal goal = goal_given ? *goal_given : environment.scene().goal.nominal();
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
