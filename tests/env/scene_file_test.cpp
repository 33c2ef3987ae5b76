#include "uavbench/env/scene_file.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"

namespace uavbench {
namespace {

using testing::TempDir;

// A valid scene file that each bad case below breaks in exactly one place.
const std::string kValid = R"(name: test
start: {x: 20, y: 20, z: 10, psi: 3.9, psi_dot: 0}
goal: {x: 0, y: 0}
kinematics: {v1: 2, v2: 0.5, dt: 0.1, tau: [-0.5, 0.5]}
obstacles:
  - {x: 5, y: 5, radius: 1}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test setup: '" + from + "' not in the scene");
  return text.replace(at, from.size(), to);
}

// Loads `yaml` from a file and returns the InputError message ("" if none).
std::string load_error(const std::string& yaml) {
  TempDir dir;
  const std::string file = dir.write("scene.yaml", yaml);
  try {
    load_scene(file);
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file), std::string::npos) << "message does not name the file: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
    return message;
  }
  return "";
}

TEST(SceneFileTest, ValidTestSceneLoads) { EXPECT_EQ(load_error(kValid), ""); }

TEST(SceneFileTest, BuiltinScenesMatchThePaper) {
  EXPECT_EQ(builtin_scene_names(),
            (std::vector<std::string>{"env1", "env1-random", "env2", "env2-random", "env2a", "env2b"}));
  const Scene env1 = load_scene("env1");
  EXPECT_EQ(env1.kinematics, KinematicParams{});  // Table I
  EXPECT_EQ(env1.reward, RewardParams{});
  EXPECT_NEAR(env1.start.nominal().psi, 5.0 * std::numbers::pi / 4.0, 1e-15);
  EXPECT_TRUE(env1.obstacles.empty());
  EXPECT_EQ(load_scene("env2").obstacles.size(), 9u);
  EXPECT_EQ(load_scene("env2a").kinematics.v1, 8.0);
  EXPECT_EQ(load_scene("env2b").obstacles.size(), 16u);
}

TEST(SceneFileTest, ShownYamlLoadsBackToTheSameScene) {
  for (const std::string& name : builtin_scene_names()) {
    const Scene scene = load_scene(name);
    EXPECT_EQ(parse_scene_yaml(scene_to_yaml(scene), "shown"), scene) << name;
  }
  Scene ranged = load_scene("env2");
  ranged.start.x = {15.5, 20.25};
  ranged.start.psi = {3.0, 4.1};
  ranged.goal.y = {-0.1, 0.3};
  ranged.terminate_on_collision = true;
  ranged.body_radius = 0.123456789012345678;
  EXPECT_EQ(parse_scene_yaml(scene_to_yaml(ranged), "shown"), ranged);
}

TEST(SceneFileTest, MissingFieldsTakeThePaperDefaults) {
  const Scene scene = parse_scene_yaml("name: bare\n", "bare");
  EXPECT_EQ(scene.kinematics, KinematicParams{});
  EXPECT_EQ(scene.start, StartSpec{});
  EXPECT_EQ(scene.body_radius, 0.1);
}

struct BadScene {
  const char* what;
  std::string yaml;
  const char* expected_in_message;
};

// Named in test output by what it breaks, not by its bytes.
void PrintTo(const BadScene& bad, std::ostream* os) { *os << bad.what; }

class BadSceneFileTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneFileTest, IsRefusedWithFileFieldAndReason) {
  const std::string message = load_error(GetParam().yaml);
  ASSERT_NE(message, "") << GetParam().what << " was accepted";
  EXPECT_NE(message.find(GetParam().expected_in_message), std::string::npos)
      << GetParam().what << ": message '" << message << "' lacks '" << GetParam().expected_in_message << "'";
}

INSTANTIATE_TEST_SUITE_P(
    EveryClass, BadSceneFileTest,
    ::testing::Values(
        BadScene{"not YAML", "name: [unclosed\n", "not valid YAML"},
        BadScene{"empty file", "", "empty scene file"},
        BadScene{"a list, not a mapping", "- 1\n- 2\n", "expected a mapping"},
        BadScene{"unknown top-level field", kValid + "wind: 3\n", "'wind': unknown field"},
        // yaml-cpp keeps both and reads the first: the second would be ignored.
        BadScene{"a key given twice", replace(kValid, "v1: 2,", "v1: 2, v1: 3,"), "'kinematics.v1': given twice"},
        BadScene{"a top-level key given twice", kValid + "name: other\n", "'name': given twice"},
        BadScene{"a key that is a list", replace(kValid, "dt: 0.1", "dt: 0.1, [1, 2]: 3"), "'kinematics': a key that is a list"},
        BadScene{"unknown nested field", replace(kValid, "dt: 0.1", "dt: 0.1, drag: 1"), "'kinematics.drag': unknown field"},
        BadScene{"missing name", replace(kValid, "name: test\n", ""), "'name': missing"},
        BadScene{"obstacle without radius", replace(kValid, ", radius: 1}", "}"), "'obstacles[0].radius': missing"},
        BadScene{"wrong type: text for a number", replace(kValid, "v1: 2", "v1: fast"), "'kinematics.v1': expected a finite number"},
        BadScene{"wrong type: list for a number", replace(kValid, "v1: 2", "v1: [1, 2]"), "'kinematics.v1': expected a number"},
        BadScene{"wrong type: obstacles not a list", replace(kValid, "obstacles:\n  - {x: 5, y: 5, radius: 1}\n", "obstacles: 3\n"), "'obstacles': expected a list"},
        BadScene{"wrong type: boolean", kValid + "terminate_on_collision: maybe\n", "expected true or false"},
        BadScene{"NaN", replace(kValid, "x: 20,", "x: .nan,"), "'start.x': expected a finite number"},
        BadScene{"infinity", replace(kValid, "v2: 0.5", "v2: .inf"), "'kinematics.v2': expected a finite number"},
        BadScene{"negative radius", replace(kValid, "radius: 1", "radius: -1"), "'obstacles[0].radius': must be > 0"},
        BadScene{"negative speed", replace(kValid, "v1: 2", "v1: -2"), "'kinematics.v1': must be > 0"},
        BadScene{"zero descent speed", replace(kValid, "v2: 0.5", "v2: 0"), "'kinematics.v2': must be > 0"},
        BadScene{"dt zero", replace(kValid, "dt: 0.1", "dt: 0"), "'kinematics.dt': must be > 0"},
        BadScene{"dt negative", replace(kValid, "dt: 0.1", "dt: -0.1"), "'kinematics.dt': must be > 0"},
        BadScene{"empty torque range", replace(kValid, "tau: [-0.5, 0.5]", "tau: [0.5, -0.5]"), "'kinematics.tau': empty range"},
        BadScene{"zero-width torque range", replace(kValid, "tau: [-0.5, 0.5]", "tau: [0.5, 0.5]"), "'kinematics.tau': empty torque range"},
        BadScene{"empty start range", replace(kValid, "x: 20,", "x: [20, 10],"), "'start.x': empty range"},
        BadScene{"start on the ground", replace(kValid, "z: 10", "z: 0"), "'start.z': must be above the ground"},
        BadScene{"obstacle covering the start", replace(kValid, "{x: 5, y: 5, radius: 1}", "{x: 20.5, y: 20, radius: 1}"), "'obstacles[0]': covers the start"},
        BadScene{"obstacle covering a ranged start", replace(replace(kValid, "x: 20,", "x: [10, 20],"), "{x: 5, y: 5, radius: 1}", "{x: 14, y: 21.05, radius: 1}"), "covers the start"},
        BadScene{"obstacle covering the landing square", replace(kValid, "{x: 5, y: 5, radius: 1}", "{x: 1, y: 0.5, radius: 1}"), "'obstacles[0]': covers the landing square"},
        BadScene{"negative body radius", kValid + "body_radius: -0.1\n", "'body_radius': must be >= 0"},
        BadScene{"negative reward weight", kValid + "reward: {k1: -1}\n", "'reward.k1': must be >= 0"},
        BadScene{"empty landing square", kValid + "landing: {lx: 0}\n", "'landing.lx': must be > 0"},
        BadScene{"empty bounds", kValid + "bounds: {x: [3, 3]}\n", "'bounds.x': empty bounds"},
        // Finite but extreme numbers: FCL's tree building overflowed, a return became null.
        BadScene{"obstacle far beyond any scene", kValid + "  - {x: 1e200, y: 15, radius: 1}\n", "'obstacles[1].x': magnitude 1e+200 is beyond the limit"},
        BadScene{"altitude bounds of 1e308", kValid + "bounds: {z: [-1e308, 1e308]}\n", "'bounds.z[0]': magnitude"},
        BadScene{"speed of 1e308", replace(kValid, "v1: 2", "v1: 1e308"), "'kinematics.v1': magnitude"},
        BadScene{"huge reward weight", kValid + "reward: {c2: 1e300}\n", "'reward.c2': magnitude"},
        BadScene{"huge torque bound", replace(kValid, "tau: [-0.5, 0.5]", "tau: [-0.5, 1e10]"), "'kinematics.tau[1]': magnitude"},
        BadScene{"endless episode", replace(replace(kValid, "v2: 0.5", "v2: 1e-9"), "dt: 0.1", "dt: 0.001"), "more than 1000000 steps"}),
    [](const ::testing::TestParamInfo<BadScene>& info) {
      std::string name = info.param.what;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(SceneFileTest, UnknownSceneNameListsTheBuiltins) {
  try {
    load_scene("env9");
    FAIL() << "env9 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("env1, env1-random, env2, env2-random, env2a, env2b"), std::string::npos) << e.what();
  }
}

TEST(SceneFileTest, DirectoryIsNotAScene) {
  TempDir dir;
  EXPECT_THROW(load_scene(dir.path().string()), InputError);
}

}  // namespace
}  // namespace uavbench
