#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "uavbench/core/io.hpp"

namespace uavbench::testing {

// One finished cell of a suite output directory, made by hand: what the
// report reads of it (docs/cli.md, "A suite's cell files"), nothing run.
struct FakeCell {
  std::string method;
  std::string kind = "learner";  // or "planner"
  std::string scene = "env2";    // a built-in scene, so that figures can load it
  std::uint64_t seed = 1;
  int method_index = 0;
  int scene_index = 0;
  double total_return = -30.0;  // the replay's return; a learner's curve.csv ends at it too
};

// Writes ROOT/cells/METHOD/SCENE/seed-K/ with cell.json, eval/summary.json,
// the final path and, for a learner, a three-episode train/curve.csv.
inline void write_finished_cell(const std::filesystem::path& root, const FakeCell& c) {
  const std::filesystem::path dir = root / "cells" / c.method / c.scene / ("seed-" + std::to_string(c.seed));
  const std::string step = c.kind == "learner" ? "train" : "plan";
  std::filesystem::create_directories(dir / "eval");
  std::filesystem::create_directories(dir / step);
  const std::string name = c.method.substr(0, c.method.find('+'));
  write_file_atomically((dir / "cell.json").string(),
                        "{\"method\": \"" + c.method + "\", \"kind\": \"" + c.kind + "\", \"name\": \"" + name +
                            "\", \"scene\": \"" + c.scene + "\", \"scene_ref\": \"" + c.scene + "\", \"seed\": " +
                            std::to_string(c.seed) + ", \"method_index\": " + std::to_string(c.method_index) +
                            ", \"scene_index\": " + std::to_string(c.scene_index) + ", \"status\": \"finished\"}");
  write_file_atomically((dir / "eval" / "summary.json").string(),
                        "{\"success\": true, \"collided\": false, \"return\": " + format_double(c.total_return) +
                            ", \"min_clearance\": 1.5, \"track_rms_pos\": 0.001, \"track_max_pos\": 0.002, "
                            "\"track_rms_yaw\": 0.001, \"track_max_yaw\": 0.002, \"track_saturated_fraction\": 0, "
                            "\"track_tilt_limited_fraction\": 0, \"vehicle\": \"default\"}");
  write_file_atomically((dir / step / "path.csv").string(),
                        "t,x,y,z,psi,psi_dot,tau\n0,20,20,10,3.9,0,0.1\n0.1,19.4,19.4,10,3.9,0.1,0\n");
  if (c.kind == "learner") {
    write_file_atomically((dir / "train" / "curve.csv").string(),
                          "episode,steps,return,success,collided,wall_s\n1,200,-130,0,0,1\n2,150,-80,0,1,2\n3,40," +
                              format_double(c.total_return) + ",1,0,3\n");
  }
}

}  // namespace uavbench::testing
