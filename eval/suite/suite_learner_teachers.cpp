#include "uavbench/eval/suite/suite_learner_teachers.hpp"

#include <filesystem>

#include "uavbench/core/error.hpp"
#include "uavbench/eval/queries/demonstration_library.hpp"
#include "uavbench/eval/suite/demonstration_source.hpp"
#include "uavbench/eval/suite/demonstration_teacher.hpp"
#include "uavbench/rl/training/demonstration.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"

namespace uavbench {

namespace {

// The first of `scenes` without a UAV scene (a MuJoCo task); "" if none.
std::string first_scene_without_uav_scene(const std::vector<std::string>& scenes) {
  for (const std::string& scene : scenes) {
    if (!rl::environment_kind_traits(scene).uav_scene) return scene;
  }
  return "";
}

}  // namespace

std::string suite_relative_path(const YamlReader& r, const std::string& file) {
  const std::filesystem::path path = file;
  if (path.is_absolute()) return file;
  return (std::filesystem::absolute(r.origin()).parent_path() / path).lexically_normal().string();
}

std::vector<std::string> read_learner_demonstrations(const YamlReader& r, const YAML::Node& demos, const std::string& field,
                                                     const std::vector<std::string>& scenes) {
  std::vector<std::string> result;
  if (!demos.IsSequence()) r.fail(field + ".demonstrations", "expected a list of planner:NAME[:SECONDS][:KEY=VALUE]..., library:DIR or path files");
  if (const std::string mujoco = first_scene_without_uav_scene(scenes); !mujoco.empty()) {
    r.fail(field + ".demonstrations", "demonstrations are paths of a UAV scene, and the learner also runs on " +
                                          mujoco + " (give it 'scenes:' without the MuJoCo tasks)");
  }
  for (std::size_t k = 0; k < demos.size(); ++k) {
    const std::string at = field + ".demonstrations[" + std::to_string(k) + "]";
    std::string spec = r.text(demos[k], at);
    try {
      const rl::DemonstrationSource source = rl::parse_demonstration_source(spec);
      if (source.from_planner()) {
        make_demonstration_planner(source);  // an unknown planner or setting fails here
      } else if (source.from_library()) {
        const std::string library = suite_relative_path(r, source.library);
        eval::read_library_manifest(library);  // not a library: fails here
        spec = "library:" + library;
        // In two appends: GCC 12 warns falsely (-Wrestrict) of ":" + std::to_string(...).
        if (source.library_entries > 0) spec.append(1, ':').append(std::to_string(source.library_entries));
      } else {
        spec = suite_relative_path(r, source.file);
      }
    } catch (const InputError& e) {
      r.fail(at, e.what());
    }
    result.push_back(spec);
  }
  return result;
}

std::string read_learner_fallback(const YamlReader& r, const YAML::Node& node, const std::string& field,
                                  const std::vector<std::string>& scenes, const std::map<std::string, std::vector<std::string>>& queries) {
  const std::string at = field + ".fallback";
  const std::string spec = r.text(node, at);
  try {
    eval::DemonstrationTeacher{spec};  // an unknown planner, setting or chain fails here
  } catch (const InputError& e) {
    // The teacher speaks of `demos --teacher`; here the key is fallback.
    const std::string why = e.what();
    const std::string flag = "--teacher " + spec + ": ";
    r.fail(at, why.rfind(flag, 0) == 0 ? why.substr(flag.size()) : why);
  }
  for (const std::string& scene : scenes) {
    if (queries.count(scene) == 0) {
      r.fail(at, "a fallback answers queries, and " + scene +
                     " has no query file (give the scene one under 'queries:', or the learner 'scenes:' without it)");
    }
  }
  return spec;
}

}  // namespace uavbench
