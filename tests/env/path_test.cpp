#include "uavbench/env/path.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

using testing::TempDir;

std::string read_error(const std::string& csv) {
  TempDir dir;
  const std::string file = dir.write("path.csv", csv);
  try {
    read_path_csv(file);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    return e.what();
  }
  return "";
}

TEST(PathTest, CsvRoundTripIsBitExact) {
  std::vector<double> torques;
  for (int i = 0; i < 60; ++i) torques.push_back(0.3 * std::sin(0.37 * i));
  const Flight flight = fly(load_scene("env2"), torques);
  TempDir dir;
  write_path_csv(flight.path, dir.file("path.csv"));
  const Path back = read_path_csv(dir.file("path.csv"));
  ASSERT_EQ(back.size(), flight.path.size());
  EXPECT_EQ(max_state_difference(back, flight.path), 0.0);
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back.samples[i].tau, flight.path.samples[i].tau);
    EXPECT_EQ(back.samples[i].t, flight.path.samples[i].t);
  }
  EXPECT_EQ(back.samples.back().tau, 0.0);  // the last state applies nothing
}

TEST(PathTest, ReplayOfAWrittenPathReproducesItsReturn) {
  const Scene scene = load_scene("env2b");
  std::vector<double> torques(40, 0.2);
  const Flight flight = fly(scene, torques);
  TempDir dir;
  write_path_csv(flight.path, dir.file("path.csv"));
  const Flight again = replay(scene, read_path_csv(dir.file("path.csv")));
  EXPECT_EQ(again.total_return, flight.total_return);
  EXPECT_EQ(max_state_difference(again.path, flight.path), 0.0);
}

TEST(PathTest, ColumnsAreFoundByNameAndExtraColumnsIgnored) {
  TempDir dir;
  const std::string file = dir.write("p.csv", "tau,reward,t,psi_dot,psi,z,y,x\n0.5,9,0,0,1,10,2,3\n0,9,0.1,0.05,1,9.95,2.1,3.1\n");
  const Path p = read_path_csv(file);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.samples[0].state, (UavState{3.0, 2.0, 10.0, 1.0, 0.0}));
  EXPECT_EQ(p.samples[0].tau, 0.5);
}

TEST(PathTest, BadFilesAreRefusedWithLineAndReason) {
  const std::string header = "t,x,y,z,psi,psi_dot,tau\n";
  EXPECT_NE(read_error("").find("empty file"), std::string::npos);
  EXPECT_NE(read_error("t,x,y\n0,1,2\n").find("missing column 'z'"), std::string::npos);
  EXPECT_NE(read_error(header).find("no rows"), std::string::npos);
  EXPECT_NE(read_error(header + "0,1,2,3,4,5,abc\n").find(":2: column 'tau': not a finite number: 'abc'"),
            std::string::npos);
  EXPECT_NE(read_error(header + "0,1,2,3,4,5,6\n0,1,nan,3,4,5,6\n").find(":3: column 'y'"), std::string::npos);
  EXPECT_NE(read_error(header + "0,1,2,3,4,5\n").find("6 fields, header has 7"), std::string::npos);
  EXPECT_THROW(read_path_csv("/nonexistent/path.csv"), InputError);
}

// A path flown in a scene must start where the scene starts: a flight ends
// when it comes down, so one from 4e20 m up (a fuzzer's input) would fly for
// ever instead of being refused.
TEST(PathTest, APathThatStartsOutsideTheScenesStartIsRefused) {
  const Scene scene = load_scene("env2");
  const Path path = fly(scene, std::vector<double>{}).path;
  EXPECT_NO_THROW(check_path_for_scene(path, scene, "ok.csv"));
  Path high = path;
  high.samples.front().state.z = 4.4e20;
  try {
    check_path_for_scene(high, scene, "high.csv");
    FAIL() << "a start far above the scene was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("high.csv: starts at z = ", 0), 0u) << message;
    EXPECT_NE(message.find(", outside the start range [10, 10] of scene 'env2'"), std::string::npos) << message;
  }
  Path turned = path;
  turned.samples.front().state.psi += 1e-3;
  EXPECT_THROW(check_path_for_scene(turned, scene, "turned.csv"), InputError);
  Path resampled = path;
  resampled.samples[1].t += 0.5 * scene.kinematics.dt;
  EXPECT_THROW(check_path_for_scene(resampled, scene, "resampled.csv"), InputError);
}

}  // namespace
}  // namespace uavbench
