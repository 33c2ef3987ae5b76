#pragma once

#include <cctype>
#include <string>

#include <gtest/gtest.h>

namespace uavbench::rl::testing {

// A gtest name for a registry name, for tests parameterised over every
// registered agent ("ddpg-her" -> "ddpg_her").
inline std::string registry_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

}  // namespace uavbench::rl::testing
