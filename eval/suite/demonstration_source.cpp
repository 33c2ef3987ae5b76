#include "uavbench/eval/suite/demonstration_source.hpp"

#include <memory>

#include "uavbench/core/error.hpp"
#include "uavbench/core/scratch_directory.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/eval/queries/demonstration_library.hpp"
#include "uavbench/eval/suite/demonstration_teacher.hpp"
#include "uavbench/planners/planner_registry.hpp"
#include "uavbench/rl/training/demonstration.hpp"
#include "uavbench/rl/nn/random.hpp"

namespace uavbench {

std::uint64_t demonstration_planner_seed(std::uint64_t run_seed) {
  return rl::derive_seed(run_seed, rl::RandomStream::kDemonstrationPlanner);
}

std::unique_ptr<Planner> make_demonstration_planner(const rl::DemonstrationSource& source) {
  std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(source.planner).make();
  for (const auto& [key, value] : source.planner_settings) {
    try {
      planner->settings().set(key, value, source.planner);
    } catch (const InputError& error) {
      throw InputError("--demonstrations " + source.spec + ": " + error.what());
    }
  }
  return planner;
}

rl::DemonstrationInput make_demonstration(const std::string& spec, const Scene& scene, std::uint64_t run_seed) {
  const rl::DemonstrationSource source = rl::parse_demonstration_source(spec);
  if (source.from_library()) {
    throw InputError("--demonstrations " + spec + ": a library is many demonstrations (make_demonstrations)");
  }
  rl::DemonstrationInput input;
  input.spec = spec;
  input.record.source = spec;
  if (!source.from_planner()) {
    try {
      input.path = read_path_csv(source.file);
      check_path_for_scene(input.path, scene, source.file);
    } catch (const InputError& error) {
      throw InputError("--demonstrations " + spec + ": not a path file (" + error.what() + ")");
    }
    if (input.path.empty()) throw InputError("--demonstrations " + spec + ": the path file has no states");
    return input;
  }
  std::unique_ptr<Planner> planner = make_demonstration_planner(source);
  const double seconds = source.seconds > 0.0 ? source.seconds : rl::kDefaultDemonstrationSeconds;
  const std::uint64_t seed = demonstration_planner_seed(run_seed);
  const PlanResult result = planner->plan(scene, PlanBudget{seconds}, seed);
  input.record.planner = source.planner;
  for (const auto& [key, value] : planner->settings().values()) input.record.planner_settings[key] = value;
  input.record.planner_status = to_string(result.status);
  input.record.planning_time_s = result.planning_time_s;
  input.record.time_limit_s = seconds;
  input.record.planner_seed = seed;
  if (result.path.empty()) {
    throw InputError("--demonstrations " + spec + ": the planner found no path (" + to_string(result.status) +
                     (result.message.empty() ? "" : ": " + result.message) + ")");
  }
  input.path = result.path;
  return input;
}

rl::StateTeacher make_state_teacher(const std::string& spec, const Scene& scene) {
  auto teacher = std::make_shared<const eval::DemonstrationTeacher>(spec);
  auto scratch = std::make_shared<const ScratchDirectory>("teacher");
  return [teacher, scratch, scene](const UavState& from, const Goal& goal, std::uint64_t seed) {
    Query query;
    query.start = from;
    query.goal = goal;
    const eval::TeacherAnswer answer = teacher->answer(scene, query, seed, scratch->path());
    return rl::TeacherLabel{answer.path, answer.entry.planning_time_s};
  };
}

std::vector<rl::DemonstrationInput> make_demonstrations(const std::string& spec, const Scene& scene,
                                                        std::uint64_t run_seed) {
  const rl::DemonstrationSource source = rl::parse_demonstration_source(spec);
  if (!source.from_library()) return {make_demonstration(spec, scene, run_seed)};
  std::vector<rl::DemonstrationInput> inputs;
  try {
    const eval::LibraryManifest manifest = eval::read_library_manifest(source.library);
    for (eval::LibraryDemonstration& entry :
         eval::read_library_demonstrations(source.library, scene, source.library_entries)) {
      rl::DemonstrationInput input;
      input.spec = spec;
      input.record.source = spec;
      input.record.planner = manifest.teacher;
      input.record.planner_status = "library";
      input.record.planning_time_s = entry.planning_time_s;
      input.record.planner_seed = manifest.seed;  // the library's: each entry's query comes from it and the index
      input.path = std::move(entry.path);
      input.goal = entry.query.goal;
      inputs.push_back(std::move(input));
    }
  } catch (const InputError& error) {
    throw InputError("--demonstrations " + spec + ": " + error.what());
  }
  if (inputs.empty()) throw InputError("--demonstrations " + spec + ": the library has no clean entry");
  return inputs;
}

}  // namespace uavbench
