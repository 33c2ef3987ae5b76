#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uavbench/rl/nn/tensor.hpp"

namespace uavbench::rl {

// Little-endian binary serialisation into a string, for checkpoints. The
// string is written to disk in one atomic step (io.hpp) by its owner.
class BinaryWriter {
 public:
  void write_u32(std::uint32_t value);
  void write_u64(std::uint64_t value);
  void write_f64(double value);
  void write_string(const std::string& value);
  // Size then contents; the reader checks the size it expects.
  void write_floats(const float* data, std::size_t count);
  void write_vector(const Vector& value) { write_floats(value.data(), static_cast<std::size_t>(value.size())); }
  void write_matrix(const Matrix& value);

  const std::string& bytes() const { return bytes_; }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what BinaryWriter wrote. Every read checks the remaining length and
// throws InputError("<what>: truncated ...") instead of reading past the end.
class BinaryReader {
 public:
  BinaryReader(const std::string& bytes, std::string what);
  BinaryReader(const char* data, std::size_t size, std::string what);

  std::uint32_t read_u32();
  std::uint64_t read_u64();
  double read_f64();
  std::string read_string();
  // Reads exactly `count` floats; a stored count that differs is a mismatch
  // error naming `field`.
  void read_floats(float* data, std::size_t count, const std::string& field);
  void read_vector(Vector* value, const std::string& field);  // size must already match
  void read_matrix(Matrix* value, const std::string& field);  // shape must already match

  std::size_t remaining() const { return size_ - position_; }
  const std::string& what() const { return what_; }
  // The format version of the file the bytes came from, for readers of
  // fields that older versions lack; unset: the newest.
  std::uint32_t format_version() const { return format_version_; }
  void set_format_version(std::uint32_t version) { format_version_ = version; }
  [[noreturn]] void fail(const std::string& reason) const;

 private:
  const char* take(std::size_t count);
  const char* data_;
  std::size_t size_;
  std::size_t position_ = 0;
  std::string what_;
  std::uint32_t format_version_ = UINT32_MAX;
};

// FNV-1a 64-bit: detects corruption of a checkpoint (not tampering).
std::uint64_t fnv1a64(const char* data, std::size_t size);

}  // namespace uavbench::rl
