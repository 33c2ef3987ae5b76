#include "uavbench/core/io.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "uavbench/core/error.hpp"
#include "uavbench/core/file_batch.hpp"

namespace uavbench {

void write_file_atomically(const std::string& file, const std::string& content) {
  FileBatch one;
  one.add(file, content);
  one.commit();
}

void create_output_directory(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError(option + ": empty; give a directory");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(option + " " + dir + ": cannot create the directory: " + (ec ? ec.message() : "a file is in the way"));
  }
}

void check_output_directory(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError(option + ": empty; give a directory");
  // The directory itself or, when it is still to be made, the nearest of
  // its parents that exists: a directory to write in, or refused now.
  std::filesystem::path existing(dir);
  while (true) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(existing, ec);
    if (std::filesystem::exists(status)) break;
    const bool missing = ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
    if (ec && !missing) throw InputError(option + " " + dir + ": cannot create the directory: " + ec.message());
    if (!existing.has_parent_path() || existing.parent_path() == existing) {
      existing = ".";  // a relative path's first part: made in the working directory
      break;
    }
    existing = existing.parent_path();
  }
  if (!std::filesystem::is_directory(existing)) {
    throw InputError(option + " " + dir + ": cannot create the directory: a file is in the way (" + existing.string() + ")");
  }
  if (::access(existing.c_str(), W_OK) != 0) {
    throw InputError(option + " " + dir + ": cannot write in " + existing.string() + ": " + std::strerror(errno));
  }
}

void create_output_file_directory(const std::string& file, const std::string& option) {
  if (file.empty()) throw InputError(option + ": empty; give a file name");
  const std::filesystem::path path(file);
  const std::string name = path.filename().string();
  std::error_code ec;
  if (name.empty() || name == "." || name == ".." || std::filesystem::is_directory(path, ec)) {
    throw InputError(option + " " + file + ": is a directory; give a file name");
  }
  if (!path.parent_path().empty()) {
    check_output_directory(path.parent_path().string(), option);
    create_output_directory(path.parent_path().string(), option);
  }
  check_output_file(file, option);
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

std::string read_file(const std::string& file, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file + ": is a directory, expected a file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file + ": cannot read: " + std::strerror(errno));
  }
  // Read in chunks up to one byte past the limit: the size on disk is not
  // known for pipes and devices, and a huge file must not be read whole.
  std::string text;
  char chunk[1 << 16];
  while (in && text.size() <= max_bytes) {
    in.read(chunk, sizeof(chunk));
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(file + ": read failed: " + std::strerror(errno));
  if (text.size() > max_bytes) {
    throw InputError(file + ": larger than the limit of " + std::to_string(max_bytes >> 20) + " MiB for this input");
  }
  return text;
}

bool is_valid_utf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    // Sequence length and the smallest code point it may encode (no overlong forms).
    int length = 0;
    std::uint32_t code = 0, smallest = 0;
    if (lead < 0x80) { length = 1; code = lead; }
    else if ((lead & 0xE0) == 0xC0) { length = 2; code = lead & 0x1F; smallest = 0x80; }
    else if ((lead & 0xF0) == 0xE0) { length = 3; code = lead & 0x0F; smallest = 0x800; }
    else if ((lead & 0xF8) == 0xF0) { length = 4; code = lead & 0x07; smallest = 0x10000; }
    else return false;
    if (i + static_cast<std::size_t>(length) > text.size()) return false;
    for (int k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((next & 0xC0) != 0x80) return false;
      code = (code << 6) | (next & 0x3F);
    }
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(length);
  }
  return true;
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
