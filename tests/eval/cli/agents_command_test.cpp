// `uavbench agents` and `train --help` list what the agents' registry holds,
// so an agent that a program registers from outside the tree
// (examples/custom-agent) appears in both like a built-in one.
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "uavbench/eval/cli/run_cli.hpp"
#include "uavbench/rl/agents/agent_registry.hpp"

namespace uavbench {
namespace {

// Made before main(), as a registration file of a program does.
const rl::AgentRegistration kOutsideAgent{{"outside-sac", "SAC under another name, registered by this test",
                                           [] { return rl::AgentRegistry::instance().find("sac").make(); },
                                           {{"her", "episode"}},
                                           rl::AgentCapabilities{{rl::EnvironmentKind::kUavScene}}}};

struct Output {
  int exit_code;
  std::string out;
};

// run_cli with `arguments`, its standard output captured.
Output run_in_process(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "uavbench");
  std::vector<char*> argv;
  for (std::string& a : arguments) argv.push_back(a.data());
  std::ostringstream captured;
  std::streambuf* const previous = std::cout.rdbuf(captured.rdbuf());
  const int code = run_cli(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(previous);
  return {code, captured.str()};
}

TEST(AgentsCommandTest, ListsTheBuiltInsAndARegisteredAgentWithWhatEachRuns) {
  const Output r = run_in_process({"agents"});
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("sac  soft actor-critic", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\nsacher  SAC + hindsight experience replay, the paper's Algorithm 1  "
                       "(runs UAV scenes and MuJoCo velocity-goal tasks)\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\ntd3  "), std::string::npos) << r.out;
  // Built-ins first, then additions: the test's agent is the last line.
  EXPECT_NE(r.out.find("\noutside-sac  SAC under another name, registered by this test  (runs UAV scenes)\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1, 12), "outside-sac ") << r.out;
}

TEST(AgentsCommandTest, SettingsListsTheEntrysDefaultsAndTheAgentsTunables) {
  const Output r = run_in_process({"agents", "--settings"});
  ASSERT_EQ(r.exit_code, 0);
  const std::size_t outside = r.out.find("outside-sac  ");
  ASSERT_NE(outside, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("    her = episode  (this entry's default)", outside), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("    batch_size = 256  ", outside), std::string::npos) << r.out;
}

TEST(AgentsCommandTest, TrainHelpNamesEveryRegisteredAgent) {
  const Output r = run_in_process({"train", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Train an agent (sac, ddpg, sacher, ddpg-her, td3, outside-sac) on a scene"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("one of sac, ddpg, sacher, ddpg-her, td3, outside-sac"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace uavbench
