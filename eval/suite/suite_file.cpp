#include "uavbench/eval/suite/suite_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/query.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/core/settings_file.hpp"
#include "uavbench/eval/suite/method_environment.hpp"
#include "uavbench/eval/suite/suite_learner_teachers.hpp"
#include "uavbench/core/yaml_reader.hpp"
#include "uavbench/planners/planner_registry.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "uavbench/rl/training/demonstration.hpp"
#include "uavbench/rl/agents/environment_kind.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"  // parse_locomotion_scene, check_locomotion_settings
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench {

namespace {

bool has_uav_scene(const std::string& scene) { return rl::environment_kind_traits(scene).uav_scene; }

std::string fs_stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

// Labels and scene keys name directories under cells/: they must stay there
// (no "..", no '/') and stay one plain name on every file system.
void check_directory_name(const YamlReader& r, const std::string& name, const std::string& field, const std::string& what) {
  constexpr std::size_t kMaxLength = 100;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.' && c != '+') {
      r.fail(field, what + " '" + name + "' may use only letters, digits, '-', '_', '.' and '+'");
    }
  }
  if (name.empty() || name.front() == '.') r.fail(field, what + " '" + name + "' must not be empty or begin with '.'");
  if (name.size() > kMaxLength) r.fail(field, what + " is longer than " + std::to_string(kMaxLength) + " characters");
}

// Settings as "key=value" from a mapping of setting: value.
std::vector<std::string> read_settings(const YamlReader& r, const YAML::Node& node, const std::string& field) {
  std::vector<std::string> result;
  if (!node) return result;
  if (!node.IsMap()) r.fail(field, "expected a mapping of setting: value");
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string key = r.key(entry.first, field);
    if (!seen.insert(key).second) r.fail(field + "." + key, "given twice");
    if (!entry.second.IsScalar()) r.fail(field + "." + key, "expected a single value");
    result.push_back(key + "=" + entry.second.Scalar());
  }
  return result;
}

// scenes: a non-empty list; each one loads (a bad scene is refused now, not
// in every cell) or names a MuJoCo task, and each names its own cell
// directory (its file's stem), so two scenes that would share one are refused.
void read_scenes(const YamlReader& r, const YAML::Node& scenes, SuiteSpec* spec) {
  if (!scenes || !scenes.IsSequence() || scenes.size() == 0) r.fail("scenes", "expected a non-empty list of scenes");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string field = "scenes[" + std::to_string(i) + "]";
    spec->scenes.push_back(r.text(scenes[i], field));
    try {
      if (has_uav_scene(spec->scenes.back())) {
        load_scene(resolve_suite_scene(*spec, spec->scenes.back()));
      } else {
        rl::parse_locomotion_scene(spec->scenes.back());
      }
    } catch (const InputError& e) {
      r.fail(field, e.what());
    }
    const std::string key = suite_scene_key(spec->scenes.back());
    check_directory_name(r, key, field, "scene directory name");
    for (std::size_t k = 0; k < i; ++k) {
      if (suite_scene_key(spec->scenes[k]) == key) {
        r.fail(field, "'" + spec->scenes.back() + "' and scenes[" + std::to_string(k) + "] '" + spec->scenes[k] +
                          "' would share the cell directory '" + key + "' (rename one file)");
      }
    }
  }
}

// seeds: a non-empty list of whole numbers (`field` names it in errors).
std::vector<std::uint64_t> read_seeds(const YamlReader& r, const YAML::Node& seeds, const std::string& field_name = "seeds") {
  if (!seeds || !seeds.IsSequence() || seeds.size() == 0) r.fail(field_name, "expected a non-empty list of seeds");
  std::vector<std::uint64_t> result;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const std::string field = field_name + "[" + std::to_string(i) + "]";
    std::uint64_t seed = 0;
    try {
      seed = seeds[i].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      r.fail(field, "expected a non-negative whole number");
    }
    for (std::size_t k = 0; k < result.size(); ++k) {
      if (result[k] == seed) r.fail(field, "seed " + std::to_string(seed) + " is listed twice (also " + field_name + "[" + std::to_string(k) + "])");
    }
    result.push_back(seed);
  }
  return result;
}

// eval: {vehicle: FILE}, the file relative to the suite file; "" = the
// vehicle defaults.
std::string read_vehicle_file(const YamlReader& r, const YAML::Node& eval, const std::string& origin) {
  if (!eval) return "";
  r.expect_map(eval, "eval", {"vehicle"});
  if (!eval["vehicle"]) return "";
  const std::filesystem::path vehicle = r.text(eval["vehicle"], "eval.vehicle");
  return vehicle.is_absolute() ? vehicle.string() : (std::filesystem::absolute(origin).parent_path() / vehicle).string();
}

// A method's own scenes: some of the suite's, each once.
std::vector<std::string> read_method_scenes(const YamlReader& r, const YAML::Node& node, const std::string& field,
                                            const SuiteSpec& spec) {
  if (!node.IsSequence() || node.size() == 0) r.fail(field, "expected a non-empty list of the suite's scenes");
  std::vector<std::string> scenes;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const std::string scene = r.text(node[i], at);
    if (std::find(spec.scenes.begin(), spec.scenes.end(), scene) == spec.scenes.end()) {
      r.fail(at, "'" + scene + "' is not one of the suite's scenes");
    }
    if (std::find(scenes.begin(), scenes.end(), scene) != scenes.end()) r.fail(at, "'" + scene + "' is listed twice");
    scenes.push_back(scene);
  }
  return scenes;
}

// steps: a whole number of environment steps, within what `train --steps` takes.
std::uint64_t read_steps(const YamlReader& r, const YAML::Node& node, const std::string& field) {
  constexpr double kMaxSteps = 1099511627776.0;  // 2^40, train's --steps limit
  const double value = r.positive(node, field);
  if (value != std::floor(value)) r.fail(field, "expected a whole number of environment steps");
  if (value > kMaxSteps) r.fail(field, "at most 2^40 environment steps");
  return static_cast<std::uint64_t>(value);
}

// The first of `scenes` whose kind trains for `budget`; "" if none.
std::string first_scene_with_budget(const std::vector<std::string>& scenes, rl::TrainingBudget budget) {
  const auto it = std::find_if(scenes.begin(), scenes.end(),
                               [&](const std::string& s) { return rl::environment_kind_traits(s).budget == budget; });
  return it == scenes.end() ? "" : *it;
}

// A learner's budget: `episodes` for the scenes that count them (UAV
// scenes) and `steps` for those that count environment steps (MuJoCo
// tasks), each required where it applies and refused where not, so that a
// budget that would be silently unused is a mistake found now.
void read_learner_budget(const YamlReader& r, const YAML::Node& entry, const std::string& field,
                         const std::vector<std::string>& scenes, SuiteMethod* m) {
  const std::string uav = first_scene_with_budget(scenes, rl::TrainingBudget::kEpisodes);
  const std::string mujoco = first_scene_with_budget(scenes, rl::TrainingBudget::kEnvironmentSteps);
  if (!uav.empty()) {
    if (!entry["episodes"]) r.fail(field + ".episodes", "missing: the learner runs on the UAV scene " + uav + ", which trains for episodes");
    m->episodes = r.positive_integer(entry["episodes"], field + ".episodes");
  } else if (entry["episodes"]) {
    r.fail(field + ".episodes", "the learner runs on MuJoCo scenes only, which train for 'steps' (environment steps), not episodes");
  }
  if (!mujoco.empty()) {
    if (!entry["steps"]) {
      r.fail(field + ".steps", "missing: the learner runs on the MuJoCo scene " + mujoco + ", which trains for environment steps");
    }
    m->steps = read_steps(r, entry["steps"], field + ".steps");
  } else if (entry["steps"]) {
    r.fail(field + ".steps", "the learner runs on UAV scenes only, which train for 'episodes'; steps are for MuJoCo scenes");
  }
}

// learners and planners, each checked against its registry and settings;
// labels are unique and safe as directory names.
void read_methods(const YamlReader& r, const YAML::Node& root, SuiteSpec* out) {
  SuiteSpec& spec = *out;
  std::set<std::string> labels;
  auto add_method = [&](SuiteMethod method, const std::string& field) {
    // A learner taught by planners says so: sacher+nlopt-slsqp.
    if (method.label.empty()) {
      method.label = method.name;
      for (const std::string& spec : method.demonstrations) {
        const rl::DemonstrationSource source = rl::parse_demonstration_source(spec);
        method.label += "+" + (source.from_planner()   ? source.planner
                               : source.from_library() ? std::filesystem::path(source.library).filename().string()
                                                       : fs_stem(source.file));
      }
    }
    check_directory_name(r, method.label, field + ".label", "label");
    for (std::uint64_t seed : method.seeds) {
      if (std::find(spec.seeds.begin(), spec.seeds.end(), seed) == spec.seeds.end()) {
        r.fail(field + ".seeds", "seed " + std::to_string(seed) + " is not one of the suite's seeds");
      }
    }
    if (!labels.insert(method.label).second) {
      r.fail(field, "label '" + method.label + "' is used twice (give one a 'label')");
    }
    spec.methods.push_back(std::move(method));
  };
  if (const YAML::Node learners = root["learners"]) {
    if (!learners.IsSequence()) r.fail("learners", "expected a list");
    for (std::size_t i = 0; i < learners.size(); ++i) {
      const std::string field = "learners[" + std::to_string(i) + "]";
      r.expect_map(learners[i], field, {"agent", "label", "episodes", "steps", "config", "set", "demonstrations", "fallback", "seeds", "scenes"});
      SuiteMethod m;
      m.kind = SuiteMethod::Kind::kLearner;
      m.name = r.text(learners[i]["agent"], field + ".agent");
      try {
        rl::AgentRegistry::instance().find(m.name);  // a typo fails here, not in every cell
      } catch (const InputError& e) {
        r.fail(field + ".agent", e.what());
      }
      if (learners[i]["label"]) m.label = r.text(learners[i]["label"], field + ".label");
      if (learners[i]["scenes"]) m.scenes = read_method_scenes(r, learners[i]["scenes"], field + ".scenes", spec);
      const std::vector<std::string>& scenes = m.scenes.empty() ? spec.scenes : m.scenes;
      // What its entry says it can run (an agent that relabels goals needs
      // them): refused here rather than skipped, so that no cell goes missing unsaid.
      for (std::size_t k = 0; k < scenes.size(); ++k) {
        if (const auto why = why_method_cannot_run(m, scenes[k])) {
          r.fail(m.scenes.empty() ? field : field + ".scenes[" + std::to_string(k) + "]",
                 *why + (m.scenes.empty() ? "; give it 'scenes:' without it" : ""));
        }
      }
      read_learner_budget(r, learners[i], field, scenes, &m);
      if (learners[i]["seeds"]) m.seeds = read_seeds(r, learners[i]["seeds"], field + ".seeds");
      // A recipe's file first (relative to the suite file), then `set`, which wins.
      if (learners[i]["config"]) {
        const std::string file = suite_relative_path(r, r.text(learners[i]["config"], field + ".config"));
        try {
          for (const auto& [key, value] : read_settings_yaml(file)) m.settings.push_back(key + "=" + value);
        } catch (const InputError& e) {
          r.fail(field + ".config", e.what());
        }
      }
      for (std::string& setting : read_settings(r, learners[i]["set"], field + ".set")) {
        m.settings.push_back(std::move(setting));
      }
      if (learners[i]["demonstrations"]) {
        m.demonstrations = read_learner_demonstrations(r, learners[i]["demonstrations"], field, scenes);
      }
      if (learners[i]["fallback"]) m.fallback = read_learner_fallback(r, learners[i]["fallback"], field, scenes, spec.queries);
      // An unknown or out-of-range setting fails here, not in every cell:
      // checked against each training loop the learner meets.
      SettingList list;
      for (const std::string& s : m.settings) list.push_back(*split_setting(s));  // "key=value" by read_settings
      const bool both = m.episodes > 0 && m.steps > 0;
      try {
        if (m.episodes > 0) rl::check_training_settings(m.name, list);
      } catch (const InputError& e) {
        r.fail(field + ".set", (both ? "on the UAV scenes: " : "") + std::string(e.what()));
      }
      try {
        if (m.steps > 0) rl::check_locomotion_settings(m.name, list);
      } catch (const InputError& e) {
        r.fail(field + ".set", (both ? "on the MuJoCo scenes: " : "") + std::string(e.what()));
      }
      add_method(std::move(m), field);
    }
  }
  if (const YAML::Node planners = root["planners"]) {
    if (!planners.IsSequence()) r.fail("planners", "expected a list");
    for (std::size_t i = 0; i < planners.size(); ++i) {
      const std::string field = "planners[" + std::to_string(i) + "]";
      r.expect_map(planners[i], field, {"planner", "label", "time_limit", "set", "seeds", "scenes"});
      SuiteMethod m;
      m.kind = SuiteMethod::Kind::kPlanner;
      m.name = r.text(planners[i]["planner"], field + ".planner");
      try {
        PlannerRegistry::instance().find(m.name);
      } catch (const InputError& e) {
        r.fail(field + ".planner", e.what());
      }
      if (planners[i]["label"]) m.label = r.text(planners[i]["label"], field + ".label");
      m.time_limit_s = r.positive(planners[i]["time_limit"], field + ".time_limit");
      if (planners[i]["seeds"]) m.seeds = read_seeds(r, planners[i]["seeds"], field + ".seeds");
      if (planners[i]["scenes"]) {
        m.scenes = read_method_scenes(r, planners[i]["scenes"], field + ".scenes", spec);
        for (const std::string& scene : m.scenes) {
          if (const auto why = why_method_cannot_run(m, scene)) r.fail(field + ".scenes", *why);
        }
      } else if (std::none_of(spec.scenes.begin(), spec.scenes.end(),
                              [&](const std::string& scene) { return method_can_run(m, scene); })) {
        // Without 'scenes:' a planner runs those of the suite's it can.
        r.fail(field, "the suite's scenes are all MuJoCo tasks, which planners cannot run");
      }
      if (m.time_limit_s > kMaxTimeLimitS) {
        r.fail(field + ".time_limit", "at most " + format_double(kMaxTimeLimitS) + " s (a planner's deadline must be a clock time)");
      }
      m.settings = read_settings(r, planners[i]["set"], field + ".set");
      try {
        const std::unique_ptr<Planner> planner = PlannerRegistry::instance().find(m.name).make();
        for (const std::string& s : m.settings) planner->settings().assign(s, m.name);
      } catch (const InputError& e) {
        r.fail(field + ".set", e.what());
      }
      add_method(std::move(m), field);
    }
  }
}

// One query file of `scene` at `field`, relative to the suite file, read
// and checked against its scene now rather than in every cell.
std::string read_query_file(const YamlReader& r, const YAML::Node& node, const std::string& field, const SuiteSpec& spec,
                            const std::string& scene) {
  const std::string absolute = suite_relative_path(r, r.text(node, field));
  try {
    check_queries_for_scene(read_queries_csv(absolute), load_scene(resolve_suite_scene(spec, scene)), absolute);
  } catch (const InputError& e) {
    r.fail(field, e.what());
  }
  return absolute;
}

// queries: {SCENE: FILE or [FILE, FILE, ...]}: each scene's query files,
// the first answered into queries/ as a single file is, each further one
// into its own step (cell_files.hpp, queries_step_files).
std::map<std::string, std::vector<std::string>> read_query_files(const YamlReader& r, const YAML::Node& node, const SuiteSpec& spec) {
  std::map<std::string, std::vector<std::string>> files;
  if (!node) return files;
  if (!node.IsMap()) r.fail("queries", "expected a map of scene: query file (or list of query files)");
  for (const auto& entry : node) {
    const std::string scene = r.text(entry.first, "queries");
    const std::string field = "queries." + scene;
    if (files.count(scene) != 0) r.fail(field, "given twice");  // yaml-cpp keeps both keys; the map would keep the last
    if (std::find(spec.scenes.begin(), spec.scenes.end(), scene) == spec.scenes.end()) {
      r.fail(field, "not one of the suite's scenes");
    }
    if (!has_uav_scene(scene)) {
      r.fail(field, "a " + std::string(rl::environment_kind_traits(scene).name) +
                        " has no start and goal to query; queries are for randomised UAV scenes");
    }
    std::vector<std::string>& scene_files = files[scene];
    if (!entry.second.IsSequence()) {
      scene_files.push_back(read_query_file(r, entry.second, field, spec, scene));
      continue;
    }
    if (entry.second.size() == 0) r.fail(field, "an empty list; give one query file or a list of them");
    for (std::size_t i = 0; i < entry.second.size(); ++i) {
      const std::string at = field + "[" + std::to_string(i) + "]";
      const std::string file = read_query_file(r, entry.second[i], at, spec, scene);
      for (std::size_t k = 0; k < scene_files.size(); ++k) {
        if (std::filesystem::equivalent(scene_files[k], file)) {
          r.fail(at, "'" + file + "' is listed twice (also " + field + "[" + std::to_string(k) + "])");
        }
      }
      scene_files.push_back(file);
    }
  }
  return files;
}

SuiteSpec read_suite(const YAML::Node& root, const std::string& origin) {
  const YamlReader r(origin);
  r.expect_map(root, "", {"name", "scenes", "seeds", "learners", "planners", "eval", "queries"});
  SuiteSpec spec;
  spec.origin = origin;
  spec.name = r.text(root["name"], "name");
  read_scenes(r, root["scenes"], &spec);
  spec.seeds = read_seeds(r, root["seeds"]);
  spec.queries = read_query_files(r, root["queries"], spec);  // before the learners, whose fallback needs them
  read_methods(r, root, &spec);
  if (spec.methods.empty()) r.fail("learners", "a suite needs at least one learner or planner");
  spec.vehicle_file = read_vehicle_file(r, root["eval"], origin);
  return spec;
}

}  // namespace

SuiteSpec load_suite(const std::string& file) {
  const YAML::Node root = YamlReader(file).load(read_file(file));
  if (!root || root.IsNull()) throw InputError(file + ": empty suite file");
  try {
    return read_suite(root, file);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": malformed suite: " + e.msg);
  }
}

// A MuJoCo task's name holds a ':', which a directory name may not.
std::string suite_scene_key(const std::string& scene) {
  if (!has_uav_scene(scene)) {
    std::string key = scene;
    std::replace(key.begin(), key.end(), ':', '-');
    return key;
  }
  return std::filesystem::path(scene).stem().string();
}

std::string resolve_suite_scene(const SuiteSpec& spec, const std::string& scene) {
  if (!has_uav_scene(scene)) return scene;  // the trainer's own name, not a file
  for (const std::string& builtin : builtin_scene_names()) {
    if (builtin == scene) return scene;
  }
  const std::filesystem::path path = scene;
  if (path.is_absolute()) return scene;
  return (std::filesystem::absolute(spec.origin).parent_path() / path).lexically_normal().string();
}

std::string cell_name(const std::string& cell_dir) {
  const std::string prefix = "cells/";
  return cell_dir.rfind(prefix, 0) == 0 ? cell_dir.substr(prefix.size()) : cell_dir;
}

// Scene-major, then seed, then method: a suite stopped part-way has every
// method on its first scenes and seeds, a complete comparison so far, rather
// than one method on every scene and nothing to compare it with.
std::vector<SuiteCell> suite_cells(const SuiteSpec& spec) {
  std::vector<SuiteCell> cells;
  for (std::size_t s = 0; s < spec.scenes.size(); ++s) {
    const std::string& scene = spec.scenes[s];
    const std::string scene_key = suite_scene_key(scene);
    for (std::uint64_t seed : spec.seeds) {
      for (std::size_t m = 0; m < spec.methods.size(); ++m) {
        const SuiteMethod& method = spec.methods[m];
        if (!method.seeds.empty() && std::find(method.seeds.begin(), method.seeds.end(), seed) == method.seeds.end()) continue;
        if (!method.scenes.empty() && std::find(method.scenes.begin(), method.scenes.end(), scene) == method.scenes.end()) continue;
        // A method without scenes of its own runs those it can (docs/suites.md,
        // "What a method can run"): planners leave out the MuJoCo tasks.
        if (method.scenes.empty() && !method_can_run(method, scene)) continue;
        cells.push_back({&method, static_cast<int>(m), static_cast<int>(s), scene, seed,
                         "cells/" + method.label + "/" + scene_key + "/seed-" + std::to_string(seed)});
      }
    }
  }
  return cells;
}

}  // namespace uavbench
