#include "uavbench/core/io.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

#include "uavbench/core/error.hpp"

namespace uavbench {

void write_file_atomically(const std::string& file, const std::string& content) {
  // Unique per process so that parallel writers of the same file never share
  // a temporary; rename() then replaces the target in one step.
  const std::string temporary = file + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(file + ": cannot write: " + std::strerror(errno));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw InputError(file + ": write failed: " + std::strerror(errno));
    }
  }
  if (std::rename(temporary.c_str(), file.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw InputError(file + ": cannot replace: " + reason);
  }
}

void create_output_directory(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError(option + ": empty; give a directory");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(option + " " + dir + ": cannot create the directory: " + (ec ? ec.message() : "a file is in the way"));
  }
}

void check_output_file(const std::string& file, const std::string& option) {
  if (file.empty()) throw InputError(option + ": empty; give a file name");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(option + " " + file + ": is a directory; give a file name");
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(option + " " + file + ": the directory " + dir + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw InputError(option + " " + file + ": cannot write in " + dir + ": " + std::strerror(errno));
}

std::string read_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file + ": is a directory, expected a file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file + ": cannot read: " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string format_double(double value) {
  char buffer[64];
  // std::to_chars without a precision gives the shortest text that reads back
  // to the same double: at most max_digits10 significant digits.
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

bool parse_finite_double(const std::string& text, double* value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  while (begin < end && (*begin == ' ' || *begin == '\t')) ++begin;
  while (end > begin && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r')) --end;
  if (begin < end && *begin == '+') ++begin;
  if (begin == end) return false;
  double parsed = 0.0;
  const auto result = std::from_chars(begin, end, parsed);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(parsed)) return false;
  *value = parsed;
  return true;
}

}  // namespace uavbench
