#include "uavbench/env/path.hpp"

#include <map>
#include <sstream>

#include "uavbench/env/error.hpp"
#include "uavbench/env/io.hpp"

namespace uavbench {

std::vector<double> Path::torques() const {
  std::vector<double> result;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) result.push_back(samples[i].tau);
  return result;
}

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
  std::size_t start = 0;
  while (start < text.size() && text[start] == ' ') ++start;
  return text.substr(start);
}

}  // namespace

Path read_path_csv(const std::string& file) {
  std::istringstream in(read_file(file));
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ": empty file, expected a header t,x,y,z,psi,psi_dot,tau");

  const std::vector<std::string> header = split_csv_line(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[trimmed(header[i])] = i;
  const char* required[] = {"t", "x", "y", "z", "psi", "psi_dot", "tau"};
  std::size_t index[7];
  for (int i = 0; i < 7; ++i) {
    auto it = column.find(required[i]);
    if (it == column.end()) {
      throw InputError(file + ":1: missing column '" + required[i] + "' (header needs t,x,y,z,psi,psi_dot,tau)");
    }
    index[i] = it->second;
  }

  Path path;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty()) continue;
    const std::vector<std::string> fields = split_csv_line(line);
    if (fields.size() != header.size()) {
      throw InputError(file + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                       " fields, header has " + std::to_string(header.size()));
    }
    double v[7];
    for (int i = 0; i < 7; ++i) {
      if (!parse_finite_double(fields[index[i]], &v[i])) {
        throw InputError(file + ":" + std::to_string(line_number) + ": column '" + required[i] +
                         "': not a finite number: '" + trimmed(fields[index[i]]) + "'");
      }
    }
    path.samples.push_back({v[0], {v[1], v[2], v[3], v[4], v[5]}, v[6]});
  }
  if (path.samples.empty()) throw InputError(file + ": no rows after the header");
  return path;
}

void write_path_csv(const Path& path, const std::string& file) {
  std::string text = "t,x,y,z,psi,psi_dot,tau\n";
  for (const PathSample& p : path.samples) {
    for (double v : {p.t, p.state.x, p.state.y, p.state.z, p.state.psi, p.state.psi_dot}) {
      text += format_double(v);
      text += ',';
    }
    text += format_double(p.tau);
    text += '\n';
  }
  write_file_atomically(file, text);
}

}  // namespace uavbench
