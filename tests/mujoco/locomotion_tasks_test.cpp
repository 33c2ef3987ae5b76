#include "uavbench/mujoco/locomotion_task.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench::mujoco {
namespace {

TEST(LocomotionTasksTest, TheFourTasksAreListedSortedAndFoundByName) {
  const std::vector<std::string> expected = {"ant", "halfcheetah", "hopper", "walker2d"};
  EXPECT_EQ(locomotion_task_names(), expected);
  for (const std::string& name : expected) EXPECT_EQ(find_locomotion_task(name).name(), name);
}

TEST(LocomotionTasksTest, EachFollowsItsGymnasiumV4Task) {
  EXPECT_EQ(find_locomotion_task("hopper").gymnasium_id(), "Hopper-v4");
  EXPECT_EQ(find_locomotion_task("walker2d").gymnasium_id(), "Walker2d-v4");
  EXPECT_EQ(find_locomotion_task("halfcheetah").gymnasium_id(), "HalfCheetah-v4");
  EXPECT_EQ(find_locomotion_task("ant").gymnasium_id(), "Ant-v4");
  EXPECT_EQ(find_locomotion_task("hopper").frame_skip(), 4);
  EXPECT_EQ(find_locomotion_task("walker2d").frame_skip(), 4);
  EXPECT_EQ(find_locomotion_task("halfcheetah").frame_skip(), 5);
  EXPECT_EQ(find_locomotion_task("ant").frame_skip(), 5);
}

TEST(LocomotionTasksTest, ModelsAreBuiltIntoTheLibrary) {
  for (const std::string& name : locomotion_task_names()) {
    const std::string xml = find_locomotion_task(name).model_xml();
    EXPECT_NE(xml.find("<mujoco model=\"" + name + "\">"), std::string::npos) << name;
  }
}

TEST(LocomotionTasksTest, AnUnknownNameIsAnInputErrorNamingTheKnownOnes) {
  try {
    find_locomotion_task("humanoid");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "locomotion task 'humanoid': unknown (known: ant, halfcheetah, hopper, walker2d)");
  }
}

}  // namespace
}  // namespace uavbench::mujoco
