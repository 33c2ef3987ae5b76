#include "uavbench/core/version.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uavbench {
namespace {

TEST(VersionTest, IsTheProjectVersionOfCMake) { EXPECT_EQ(std::string(kVersion), UAVBENCH_PROJECT_VERSION); }

// Clang defines __GNUC__ too: a run record built by clang once said "GCC".
TEST(VersionTest, NamesTheCompilerThatBuiltIt) {
#if defined(__clang__)
  EXPECT_EQ(std::string(kCompiler).rfind("clang ", 0), 0u) << kCompiler;
#else
  EXPECT_EQ(std::string(kCompiler).rfind("GCC ", 0), 0u) << kCompiler;
#endif
}

}  // namespace
}  // namespace uavbench
