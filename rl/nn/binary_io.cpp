#include "uavbench/rl/nn/binary_io.hpp"

#include <cstring>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

namespace {
// Checkpoints are written and read on little-endian x86-64; memcpy of the
// native representation is little-endian there.
static_assert(sizeof(float) == 4 && sizeof(double) == 8);

template <typename T>
void append(std::string* bytes, T value) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, &value, sizeof(T));
  bytes->append(buffer, sizeof(T));
}
}  // namespace

void BinaryWriter::write_u32(std::uint32_t value) { append(&bytes_, value); }
void BinaryWriter::write_u64(std::uint64_t value) { append(&bytes_, value); }
void BinaryWriter::write_f64(double value) { append(&bytes_, value); }

void BinaryWriter::write_string(const std::string& value) {
  write_u64(value.size());
  bytes_.append(value);
}

void BinaryWriter::write_floats(const float* data, std::size_t count) {
  write_u64(count);
  bytes_.append(reinterpret_cast<const char*>(data), count * sizeof(float));
}

void BinaryWriter::write_matrix(const Matrix& value) {
  write_u64(static_cast<std::uint64_t>(value.rows()));
  write_u64(static_cast<std::uint64_t>(value.cols()));
  write_floats(value.data(), static_cast<std::size_t>(value.size()));
}

BinaryReader::BinaryReader(const std::string& bytes, std::string what)
    : BinaryReader(bytes.data(), bytes.size(), std::move(what)) {}

BinaryReader::BinaryReader(const char* data, std::size_t size, std::string what)
    : data_(data), size_(size), what_(std::move(what)) {}

void BinaryReader::fail(const std::string& reason) const { throw InputError(what_ + ": " + reason); }

const char* BinaryReader::take(std::size_t count) {
  if (count > remaining()) fail("truncated (the file ends early; was it fully written?)");
  const char* at = data_ + position_;
  position_ += count;
  return at;
}

std::uint32_t BinaryReader::read_u32() {
  std::uint32_t value;
  std::memcpy(&value, take(sizeof value), sizeof value);
  return value;
}

std::uint64_t BinaryReader::read_u64() {
  std::uint64_t value;
  std::memcpy(&value, take(sizeof value), sizeof value);
  return value;
}

double BinaryReader::read_f64() {
  double value;
  std::memcpy(&value, take(sizeof value), sizeof value);
  return value;
}

std::string BinaryReader::read_string() {
  const std::uint64_t size = read_u64();
  if (size > remaining()) fail("truncated (a string runs past the end of the file)");
  return std::string(take(size), size);
}

void BinaryReader::read_floats(float* data, std::size_t count, const std::string& field) {
  const std::uint64_t stored = read_u64();
  if (stored != count) {
    fail("mismatched " + field + ": the file holds " + std::to_string(stored) + " values, this build expects " +
         std::to_string(count));
  }
  std::memcpy(data, take(count * sizeof(float)), count * sizeof(float));
}

void BinaryReader::read_vector(Vector* value, const std::string& field) {
  read_floats(value->data(), static_cast<std::size_t>(value->size()), field);
}

void BinaryReader::read_matrix(Matrix* value, const std::string& field) {
  const std::uint64_t rows = read_u64();
  const std::uint64_t cols = read_u64();
  if (rows != static_cast<std::uint64_t>(value->rows()) || cols != static_cast<std::uint64_t>(value->cols())) {
    fail("mismatched " + field + ": the file holds a " + std::to_string(rows) + "x" + std::to_string(cols) +
         " matrix, this build expects " + std::to_string(value->rows()) + "x" + std::to_string(value->cols()));
  }
  read_floats(value->data(), static_cast<std::size_t>(value->size()), field);
}

std::uint64_t fnv1a64(const char* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace uavbench::rl
