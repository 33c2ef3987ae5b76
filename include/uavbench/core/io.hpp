#pragma once

#include <cstddef>
#include <string>

namespace uavbench {

// Writes `content` to a temporary file beside `file`, then renames it over
// `file`, so that a crash never leaves a half-written output. Throws
// InputError when the directory cannot be written.
void write_file_atomically(const std::string& file, const std::string& content);

// Makes the output directory `dir` (and its parents) for the command-line
// option `option`; InputError naming both when it cannot (empty, a file in
// the way, no permission).
void create_output_directory(const std::string& dir, const std::string& option);

// Checks up front, making nothing, that create_output_directory(dir,
// option) would succeed: `dir` is a directory to write in, or the nearest
// of its parents that exists is. A command checks its output directory
// with this when it reads its input, and makes it only once that input
// has proved good, so that a refused command leaves no directory behind.
void check_output_directory(const std::string& dir, const std::string& option);

// For an output file whose directory is made when missing: refuses a name
// that is no file name (empty, a directory, ending in '/'), and a directory
// that cannot be made, before it makes that directory.
void create_output_file_directory(const std::string& file, const std::string& option);

// Checks up front that `file` could be written later (for `option`): not
// empty, not a directory, in an existing writable directory.
void check_output_file(const std::string& file, const std::string& option);

// Largest text input read (scene, suite, vehicle, settings, paths, logs):
// far above any real one, far below what would exhaust memory once parsed.
inline constexpr std::size_t kMaxTextInputBytes = std::size_t{32} << 20;

// Reads a whole file of at most `max_bytes`; throws InputError naming it when
// it cannot be read or is larger (a device like /dev/zero included: reading
// stops at the limit).
std::string read_file(const std::string& file, std::size_t max_bytes = kMaxTextInputBytes);

// Shortest decimal text that reads back to the same double (max_digits10).
std::string format_double(double value);

// True when `text` is well-formed UTF-8 (what JSON requires of strings).
bool is_valid_utf8(const std::string& text);

// Parses a whole string as a finite double; false on anything else.
bool parse_finite_double(const std::string& text, double* value);

}  // namespace uavbench
