#include "uavbench/env/scene_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "builtin_scenes.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/reward.hpp"
#include "uavbench/core/yaml_reader.hpp"

namespace uavbench {

namespace {

// Episodes longer than this are refused: z is a clock, and a scene that
// takes millions of steps to land is a typo, not an experiment.
constexpr int kMaxEpisodeSteps = 1000000;

// Every number of a scene is at most this in magnitude (metres, seconds,
// radians, reward weights alike). A UAV scene is far smaller; the bound is
// what keeps every derived quantity finite: with at most kMaxEpisodeSteps
// steps, positions stay below 1e18 m, squared distances below 1e36 and a
// return below 1e50, and FCL's bounding boxes never overflow.
constexpr double kMaxSceneMagnitude = 1e6;
// Obstacles beyond this count are refused: the collision check is linear
// in them per step, and no scene needs more to be a hard one.
constexpr std::size_t kMaxObstacles = 100000;

void check_obstacle_count(std::size_t count, const YamlReader& r) {
  if (count > kMaxObstacles) {
    r.fail("obstacles", std::to_string(count) + " obstacles, more than the limit of " + std::to_string(kMaxObstacles));
  }
}

// Sets `*target` from `map[key]` through `read` when the key is present.
template <typename T, typename Read>
void optional_field(const YAML::Node& map, const char* key, const std::string& parent, T* target, Read read) {
  const YAML::Node node = map[key];
  if (node) *target = read(node, YamlReader::qualified(parent, key));
}

Scene read_scene(const YAML::Node& root, const YamlReader& r) {
  Scene scene;
  r.expect_map(root, "", {"name", "bounds", "start", "goal", "landing", "kinematics", "reward", "obstacles",
                          "body_radius", "terminate_on_collision"});
  scene.name = r.text(root["name"], "name");
  auto range = [&](const YAML::Node& n, const std::string& f) { return r.range(n, f); };
  auto number = [&](const YAML::Node& n, const std::string& f) { return r.number(n, f); };

  if (const YAML::Node b = root["bounds"]) {
    r.expect_map(b, "bounds", {"x", "y", "z"});
    optional_field(b, "x", "bounds", &scene.bounds.x, range);
    optional_field(b, "y", "bounds", &scene.bounds.y, range);
    optional_field(b, "z", "bounds", &scene.bounds.z, range);
  }
  if (const YAML::Node s = root["start"]) {
    r.expect_map(s, "start", {"x", "y", "z", "psi", "psi_dot"});
    optional_field(s, "x", "start", &scene.start.x, range);
    optional_field(s, "y", "start", &scene.start.y, range);
    optional_field(s, "z", "start", &scene.start.z, range);
    optional_field(s, "psi", "start", &scene.start.psi, range);
    optional_field(s, "psi_dot", "start", &scene.start.psi_dot, range);
  }
  if (const YAML::Node g = root["goal"]) {
    r.expect_map(g, "goal", {"x", "y"});
    optional_field(g, "x", "goal", &scene.goal.x, range);
    optional_field(g, "y", "goal", &scene.goal.y, range);
  }
  if (const YAML::Node l = root["landing"]) {
    r.expect_map(l, "landing", {"lx", "ly"});
    optional_field(l, "lx", "landing", &scene.landing.lx, number);
    optional_field(l, "ly", "landing", &scene.landing.ly, number);
  }
  if (const YAML::Node k = root["kinematics"]) {
    r.expect_map(k, "kinematics", {"v1", "v2", "dt", "tau"});
    optional_field(k, "v1", "kinematics", &scene.kinematics.v1, number);
    optional_field(k, "v2", "kinematics", &scene.kinematics.v2, number);
    optional_field(k, "dt", "kinematics", &scene.kinematics.dt, number);
    if (const YAML::Node tau = k["tau"]) {
      if (!tau.IsSequence()) r.fail("kinematics.tau", "expected a range [tau_min, tau_max]");
      const Range t = r.range(tau, "kinematics.tau");
      scene.kinematics.tau_min = t.lo;
      scene.kinematics.tau_max = t.hi;
    }
  }
  if (const YAML::Node w = root["reward"]) {
    r.expect_map(w, "reward", {"k1", "k2", "c1", "c2", "c3"});
    optional_field(w, "k1", "reward", &scene.reward.k1, number);
    optional_field(w, "k2", "reward", &scene.reward.k2, number);
    optional_field(w, "c1", "reward", &scene.reward.c1, number);
    optional_field(w, "c2", "reward", &scene.reward.c2, number);
    optional_field(w, "c3", "reward", &scene.reward.c3, number);
  }
  if (const YAML::Node list = root["obstacles"]) {
    if (!list.IsSequence()) r.fail("obstacles", "expected a list of {x, y, radius}");
    check_obstacle_count(list.size(), r);  // before reading them: a huge list is refused unread
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string field = "obstacles[" + std::to_string(i) + "]";
      r.expect_map(list[i], field, {"x", "y", "radius"});
      for (const char* key : {"x", "y", "radius"}) {
        if (!list[i][key]) r.fail(field + "." + key, "missing");
      }
      scene.obstacles.push_back({r.number(list[i]["x"], field + ".x"), r.number(list[i]["y"], field + ".y"),
                                 r.number(list[i]["radius"], field + ".radius")});
    }
  }
  optional_field(root, "body_radius", "", &scene.body_radius, number);
  optional_field(root, "terminate_on_collision", "", &scene.terminate_on_collision,
                 [&](const YAML::Node& n, const std::string& f) { return r.boolean(n, f); });
  return scene;
}

// Smallest distance from (px, py) to the rectangle [x.lo, x.hi] x [y.lo, y.hi].
double distance_to_rectangle(double px, double py, const Range& x, const Range& y) {
  const double dx = std::max({x.lo - px, 0.0, px - x.hi});
  const double dy = std::max({y.lo - py, 0.0, py - y.hi});
  return std::hypot(dx, dy);
}

double distance_to_start(const Scene& s, const Cylinder& o) {
  return distance_to_rectangle(o.x, o.y, s.start.x, s.start.y);
}

double distance_to_landing(const Scene& s, const Cylinder& o) {
  const Range landing_x{s.goal.x.lo - s.landing.lx, s.goal.x.hi + s.landing.lx};
  const Range landing_y{s.goal.y.lo - s.landing.ly, s.goal.y.hi + s.landing.ly};
  return distance_to_rectangle(o.x, o.y, landing_x, landing_y);
}

// A fixed range as its number, any other as [lo, hi].
std::string describe(const Range& r) {
  return r.is_fixed() ? format_double(r.lo) : "[" + format_double(r.lo) + ", " + format_double(r.hi) + "]";
}

// Refuses any number beyond kMaxSceneMagnitude, naming its field.
void check_magnitudes(const Scene& s, const YamlReader& r) {
  auto check = [&](double v, const std::string& field) {
    if (!(std::abs(v) <= kMaxSceneMagnitude)) {
      r.fail(field, "magnitude " + format_double(v) + " is beyond the limit of " + format_double(kMaxSceneMagnitude) +
                        " (keeps every derived position, distance and return finite)");
    }
  };
  auto check_range = [&](const Range& range, const std::string& field) {
    check(range.lo, range.is_fixed() ? field : field + "[0]");
    if (!range.is_fixed()) check(range.hi, field + "[1]");
  };
  check_range(s.bounds.x, "bounds.x");
  check_range(s.bounds.y, "bounds.y");
  check_range(s.bounds.z, "bounds.z");
  check_range(s.start.x, "start.x");
  check_range(s.start.y, "start.y");
  check_range(s.start.z, "start.z");
  check_range(s.start.psi, "start.psi");
  check_range(s.start.psi_dot, "start.psi_dot");
  check_range(s.goal.x, "goal.x");
  check_range(s.goal.y, "goal.y");
  check(s.landing.lx, "landing.lx");
  check(s.landing.ly, "landing.ly");
  check(s.kinematics.v1, "kinematics.v1");
  check(s.kinematics.v2, "kinematics.v2");
  check(s.kinematics.dt, "kinematics.dt");
  check(s.kinematics.tau_min, "kinematics.tau[0]");
  check(s.kinematics.tau_max, "kinematics.tau[1]");
  check(s.reward.k1, "reward.k1");
  check(s.reward.k2, "reward.k2");
  check(s.reward.c1, "reward.c1");
  check(s.reward.c2, "reward.c2");
  check(s.reward.c3, "reward.c3");
  check(s.body_radius, "body_radius");
  check_obstacle_count(s.obstacles.size(), r);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    check(s.obstacles[i].x, field + ".x");
    check(s.obstacles[i].y, field + ".y");
    check(s.obstacles[i].radius, field + ".radius");
  }
}

}  // namespace

void validate_scene(const Scene& s, const std::string& origin) {
  const YamlReader r(origin);
  check_magnitudes(s, r);
  auto positive = [&](double v, const char* field) {
    if (!(v > 0.0)) r.fail(field, "must be > 0, got " + format_double(v));
  };
  auto non_negative = [&](double v, const char* field) {
    if (!(v >= 0.0)) r.fail(field, "must be >= 0, got " + format_double(v));
  };
  positive(s.kinematics.v1, "kinematics.v1");
  positive(s.kinematics.v2, "kinematics.v2");
  positive(s.kinematics.dt, "kinematics.dt");
  if (!(s.kinematics.tau_min < s.kinematics.tau_max)) {
    r.fail("kinematics.tau", "empty torque range [" + format_double(s.kinematics.tau_min) + ", " +
                                 format_double(s.kinematics.tau_max) + "]: needs tau_min < tau_max");
  }
  non_negative(s.reward.k1, "reward.k1");
  non_negative(s.reward.k2, "reward.k2");
  non_negative(s.reward.c1, "reward.c1");
  non_negative(s.reward.c2, "reward.c2");
  non_negative(s.reward.c3, "reward.c3");
  positive(s.landing.lx, "landing.lx");
  positive(s.landing.ly, "landing.ly");
  non_negative(s.body_radius, "body_radius");
  for (const auto& [range, field] : {std::pair{s.bounds.x, "bounds.x"}, {s.bounds.y, "bounds.y"}, {s.bounds.z, "bounds.z"}}) {
    if (!(range.lo < range.hi)) r.fail(field, "empty bounds " + describe(range) + ": needs lo < hi");
  }
  if (!(s.start.z.lo > kGroundTolerance)) r.fail("start.z", "must be above the ground (> 0), got " + describe(s.start.z));
  if (s.start.z.hi / (s.kinematics.v2 * s.kinematics.dt) > kMaxEpisodeSteps) {
    r.fail("kinematics.v2", "an episode would take more than " + std::to_string(kMaxEpisodeSteps) +
                                " steps to reach the ground (z / (v2 dt))");
  }

  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Cylinder& o = s.obstacles[i];
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    if (!(o.radius > 0.0)) r.fail(field + ".radius", "must be > 0, got " + format_double(o.radius));
    // The body sphere must fit beside the obstacle at every possible start.
    if (distance_to_start(s, o) <= o.radius + s.body_radius) {
      r.fail(field, "covers the start (" + describe(s.start.x) + ", " + describe(s.start.y) + ")");
    }
    // ... and must not cover any part of any possible landing square.
    if (distance_to_landing(s, o) <= o.radius + s.body_radius) {
      r.fail(field, "covers the landing square around the goal (" + describe(s.goal.x) + ", " +
                        describe(s.goal.y) + ")");
    }
  }
}

double cylinder_room(const Scene& scene, const Cylinder& cylinder) {
  return std::min(distance_to_start(scene, cylinder), distance_to_landing(scene, cylinder)) - scene.body_radius;
}

Scene parse_scene_yaml(const std::string& yaml_text, const std::string& origin) {
  const YAML::Node root = YamlReader(origin).load(yaml_text);
  if (!root || root.IsNull()) throw InputError(origin + ": empty scene file");
  Scene scene;
  try {
    scene = read_scene(root, YamlReader(origin));
  } catch (const YAML::Exception& e) {
    // yaml-cpp throws on shapes read_scene did not expect (e.g. a key that is a list).
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": malformed scene: " + e.msg);
  }
  validate_scene(scene, origin);
  return scene;
}

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : detail::builtin_scene_texts()) names.push_back(name);
  // By name, so that env1-random follows env1 (its file sorts before it).
  std::sort(names.begin(), names.end());
  return names;
}

Scene load_scene(const std::string& name_or_path) {
  for (const auto& [name, text] : detail::builtin_scene_texts()) {
    if (name == name_or_path) return parse_scene_yaml(text, "env/scenes/" + name + ".yaml");
  }
  std::error_code ec;
  if (!std::filesystem::exists(name_or_path, ec)) {
    std::string known;
    for (const std::string& n : builtin_scene_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("scene '" + name_or_path + "': not a built-in scene (" + known + ") and no such file");
  }
  return parse_scene_yaml(read_file(name_or_path), name_or_path);
}

std::string scene_to_yaml(const Scene& s) {
  // The same text that error messages use, which is also valid YAML.
  const auto range = describe;
  auto num = [](double v) { return format_double(v); };
  std::ostringstream y;
  y << "name: " << YAML::Dump(YAML::Node(s.name)) << "\n";
  y << "bounds: {x: " << range(s.bounds.x) << ", y: " << range(s.bounds.y) << ", z: " << range(s.bounds.z) << "}\n";
  y << "start: {x: " << range(s.start.x) << ", y: " << range(s.start.y) << ", z: " << range(s.start.z)
    << ", psi: " << range(s.start.psi) << ", psi_dot: " << range(s.start.psi_dot) << "}\n";
  y << "goal: {x: " << range(s.goal.x) << ", y: " << range(s.goal.y) << "}\n";
  y << "landing: {lx: " << num(s.landing.lx) << ", ly: " << num(s.landing.ly) << "}\n";
  y << "kinematics: {v1: " << num(s.kinematics.v1) << ", v2: " << num(s.kinematics.v2) << ", dt: " << num(s.kinematics.dt)
    << ", tau: [" << num(s.kinematics.tau_min) << ", " << num(s.kinematics.tau_max) << "]}\n";
  y << "reward: {k1: " << num(s.reward.k1) << ", k2: " << num(s.reward.k2) << ", c1: " << num(s.reward.c1)
    << ", c2: " << num(s.reward.c2) << ", c3: " << num(s.reward.c3) << "}\n";
  if (s.obstacles.empty()) {
    y << "obstacles: []\n";
  } else {
    y << "obstacles:\n";
    for (const Cylinder& o : s.obstacles) {
      y << "  - {x: " << num(o.x) << ", y: " << num(o.y) << ", radius: " << num(o.radius) << "}\n";
    }
  }
  y << "body_radius: " << num(s.body_radius) << "\n";
  y << "terminate_on_collision: " << (s.terminate_on_collision ? "true" : "false") << "\n";
  return y.str();
}

}  // namespace uavbench
