#pragma once

#include <string>
#include <vector>

#include "uavbench/env/uav_state.hpp"

namespace uavbench {

class CsvTable;

// One row of a path: the state at time t and the torque applied from it.
struct PathSample {
  double t = 0.0;
  UavState state;
  double tau = 0.0;
};

// The currency of the project: every agent and planner ends in a Path, and a
// Path is always re-scored by replaying its torques (replay.hpp), never by
// trusting its producer. Samples are spaced by the scene's dt; the last
// sample's tau is 0.
struct Path {
  std::vector<PathSample> samples;

  bool empty() const { return samples.empty(); }
  std::size_t size() const { return samples.size(); }
  std::vector<double> torques() const;  // one per transition (size() - 1)
};

// CSV with header t,x,y,z,psi,psi_dot,tau. Columns are found by name and
// extra columns are ignored, so a rollout trajectory is a valid path file;
// t must increase.
// Throws InputError naming the file, the line and the reason.
Path read_path_csv(const std::string& file);
// The same from a table already read (named by its origin).
Path read_path_csv(const CsvTable& table);
// Checks that `path` has one sample per step of `dt` (its t column), so that
// replaying its torques flies what its producer meant; InputError naming
// `origin` and the sample otherwise.
void check_path_sampling(const Path& path, double dt, const std::string& origin);
// The CSV text of a path (max_digits10 digits).
std::string path_csv(const Path& path);
// Writes atomically (temporary file, then rename), max_digits10 digits.
void write_path_csv(const Path& path, const std::string& file);

}  // namespace uavbench
