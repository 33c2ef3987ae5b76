#include "uavbench/rl/training/checkpoint.hpp"

#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/env/scene_file.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"
#include "registry_param.hpp"

namespace uavbench::rl {
namespace {

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("uavbench_checkpoint_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    agent = AgentRegistry::instance().find("sacher").make();
    agent->settings().set("hidden_units", "16");
    agent->setup({7, 1, 5});
    const Scene scene = load_scene("env1");
    info.agent_name = "sacher";
    info.agent_settings = agent->settings().values();
    info.context = agent->context();
    info.normalizer = ObservationNormalizer::for_scene(scene);
    info.action_scaling = ActionScaling::for_scene(scene);
    info.episode = 25;
    file = (dir / "policy.bin").string();
    save_policy_file(file, info, *agent);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  // Loading `bytes` fails with a message containing `reason`.
  void expect_refused(const std::string& bytes, const std::string& reason) {
    const std::string bad = (dir / "bad.bin").string();
    write_file_atomically(bad, bytes);
    try {
      load_policy_file(bad);
      ADD_FAILURE() << "loaded a bad checkpoint";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  }

  std::filesystem::path dir;
  std::unique_ptr<Agent> agent;
  PolicyInfo info;
  std::string file;
};

TEST_F(CheckpointTest, RoundTripActsIdentically) {
  LoadedPolicy loaded = load_policy_file(file);
  EXPECT_EQ(loaded.info.agent_name, "sacher");
  EXPECT_EQ(loaded.info.episode, 25);
  EXPECT_EQ(loaded.info.normalizer, info.normalizer);
  EXPECT_EQ(loaded.agent->settings().get("hidden_units"), "16");
  const float observation[7] = {0.3f, 0.2f, 0.1f, 0.0f, -0.1f, 0.4f, -0.5f};
  float a = 0.0f, b = 1.0f;
  agent->act(observation, true, &a);
  loaded.agent->act(observation, true, &b);
  EXPECT_EQ(a, b);
}

TEST_F(CheckpointTest, TruncatedFileIsRefused) {
  const std::string bytes = read_file(file);
  expect_refused(bytes.substr(0, bytes.size() / 2), "truncated");
  expect_refused(bytes.substr(0, 10), "truncated");
}

TEST_F(CheckpointTest, CorruptedByteIsRefusedByTheChecksum) {
  std::string bytes = read_file(file);
  bytes[bytes.size() / 2] ^= 0x5a;
  expect_refused(bytes, "checksum");
}

TEST_F(CheckpointTest, ForeignFileIsRefused) { expect_refused("name,value\n1,2\n", "not a uavbench checkpoint"); }

TEST_F(CheckpointTest, OtherFormatVersionIsRefused) {
  std::string bytes = read_file(file);
  bytes[8] = 99;  // the version field follows the 8 magic bytes
  expect_refused(bytes, "format version 99");
}

TEST_F(CheckpointTest, TrainingStateIsNotAPolicy) {
  expect_refused(encode_checkpoint(CheckpointKind::kTrainingState, "x"), "expected a policy");
}

TEST_F(CheckpointTest, MismatchedNetworkShapeIsRefused) {
  // A payload whose settings claim 32 units but whose weights are for 16.
  const std::string payload = decode_checkpoint(read_file(file), CheckpointKind::kPolicy, file).bytes;
  PolicyInfo lying = info;
  for (auto& [key, value] : lying.agent_settings) {
    if (key == "hidden_units") value = "32";
  }
  BinaryWriter out;
  write_policy(out, lying, *agent);
  expect_refused(encode_checkpoint(CheckpointKind::kPolicy, out.bytes()), "mismatched network");
}

// SAC's target entropy defaults to -dim(A) at setup; a saved policy's value
// is given, so it survives loading whatever the action size says.
TEST_F(CheckpointTest, SacTargetEntropyIsMinusTheActionSizeUnlessGivenAndSurvivesLoading) {
  std::unique_ptr<Agent> uav = AgentRegistry::instance().find("sac").make();
  uav->setup({7, 1, 5});
  EXPECT_EQ(uav->settings().get("target_entropy"), "-1");
  std::unique_ptr<Agent> three = AgentRegistry::instance().find("sac").make();
  three->settings().set("hidden_units", "16");
  three->setup({7, 3, 5});
  EXPECT_EQ(three->settings().get("target_entropy"), "-3");

  std::unique_ptr<Agent> told = AgentRegistry::instance().find("sac").make();
  told->settings().set("hidden_units", "16");
  told->settings().set("target_entropy", "-1");
  told->setup({7, 3, 5});
  EXPECT_EQ(told->settings().get("target_entropy"), "-1");
  PolicyInfo told_info = info;
  told_info.agent_name = "sac";
  told_info.agent_settings = told->settings().values();
  told_info.context = told->context();
  const std::string told_file = (dir / "told.bin").string();
  save_policy_file(told_file, told_info, *told);
  EXPECT_EQ(load_policy_file(told_file).agent->settings().get("target_entropy"), "-1");
}

// Every registered agent's policy file loads back into an agent that acts
// as the saved one did, deterministic and exploring.
class AgentCheckpointTest : public ::testing::TestWithParam<std::string> {};

TEST_P(AgentCheckpointTest, PolicyFileRoundTripActsIdentically) {
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("uavbench_agent_checkpoint_test_" + std::to_string(::getpid()) + "_" + GetParam() + ".bin"))
                               .string();
  std::unique_ptr<Agent> agent = AgentRegistry::instance().find(GetParam()).make();
  agent->settings().set("hidden_units", "16");
  agent->setup({7, 1, 5});
  const Scene scene = load_scene("env1");
  PolicyInfo info;
  info.agent_name = GetParam();
  info.agent_settings = agent->settings().values();
  info.context = agent->context();
  info.normalizer = ObservationNormalizer::for_scene(scene);
  info.action_scaling = ActionScaling::for_scene(scene);
  save_policy_file(file, info, *agent);
  LoadedPolicy loaded = load_policy_file(file);
  std::filesystem::remove(file);
  EXPECT_EQ(loaded.info.agent_name, GetParam());
  const float observation[7] = {0.3f, 0.2f, 0.1f, 0.0f, -0.1f, 0.4f, -0.5f};
  float a = 0.0f, b = 1.0f;
  agent->act(observation, true, &a);
  loaded.agent->act(observation, true, &b);
  EXPECT_EQ(a, b);
  agent->act(observation, false, &a);
  loaded.agent->act(observation, false, &b);
  EXPECT_EQ(a, b) << "exploring";
}

INSTANTIATE_TEST_SUITE_P(Registry, AgentCheckpointTest, ::testing::ValuesIn(AgentRegistry::instance().names()),
                         testing::registry_test_name);

}  // namespace
}  // namespace uavbench::rl
