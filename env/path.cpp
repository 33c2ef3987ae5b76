#include "uavbench/env/path.hpp"

#include <cmath>

#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

std::vector<double> Path::torques() const {
  std::vector<double> result;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) result.push_back(samples[i].tau);
  return result;
}

Path read_path_csv(const std::string& file) { return read_path_csv(CsvTable::read(file)); }

Path read_path_csv(const CsvTable& table) {
  const std::string& file = table.origin();
  for (const char* column : {"t", "x", "y", "z", "psi", "psi_dot", "tau"}) {
    if (!table.has_column(column)) {
      throw InputError(file + ":1: missing column '" + column + "' (header needs t,x,y,z,psi,psi_dot,tau)");
    }
  }
  if (table.rows() == 0) throw InputError(file + ": no rows after the header");
  Path path;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    auto v = [&](const char* column) { return table.number(row, column); };
    path.samples.push_back({v("t"), {v("x"), v("y"), v("z"), v("psi"), v("psi_dot")}, v("tau")});
    if (row > 0 && !(path.samples[row].t > path.samples[row - 1].t)) {
      throw InputError(file + ":" + std::to_string(table.line_number(row)) + ": column 't': " +
                       format_double(path.samples[row].t) + " does not increase (previous " +
                       format_double(path.samples[row - 1].t) + ")");
    }
  }
  return path;
}

void check_path_sampling(const Path& path, double dt, const std::string& origin) {
  // Relative tolerance far above the rounding of t = i dt written with
  // max_digits10 digits, far below any other sampling time.
  const double tolerance = 1e-6 * dt;
  for (std::size_t i = 1; i < path.samples.size(); ++i) {
    const double step = path.samples[i].t - path.samples[i - 1].t;
    if (!(std::abs(step - dt) <= tolerance)) {
      throw InputError(origin + ": sample " + std::to_string(i) + ": column 't' steps by " + format_double(step) +
                       " s, the scene's dt is " + format_double(dt) + " s (a path is one sample per step)");
    }
  }
}

std::string path_csv(const Path& path) {
  std::string text = "t,x,y,z,psi,psi_dot,tau\n";
  for (const PathSample& p : path.samples) {
    for (double v : {p.t, p.state.x, p.state.y, p.state.z, p.state.psi, p.state.psi_dot}) {
      text += format_double(v);
      text += ',';
    }
    text += format_double(p.tau);
    text += '\n';
  }
  return text;
}

void write_path_csv(const Path& path, const std::string& file) { write_file_atomically(file, path_csv(path)); }

}  // namespace uavbench
