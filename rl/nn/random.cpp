#include "uavbench/rl/nn/random.hpp"

#include <sstream>

namespace uavbench::rl {

std::uint64_t derive_seed(std::uint64_t seed, RandomStream stream) {
  // splitmix64 of (seed, stream): nearby seeds give unrelated streams.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(stream) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void save_generator(BinaryWriter& out, const std::mt19937_64& generator) {
  std::ostringstream text;
  text << generator;
  out.write_string(text.str());
}

void load_generator(BinaryReader& in, std::mt19937_64* generator) {
  std::istringstream text(in.read_string());
  text >> *generator;
  if (!text) in.fail("corrupt random generator state");
}

void save_distribution(BinaryWriter& out, const std::normal_distribution<float>& distribution) {
  std::ostringstream text;
  text.precision(9);  // float round trip
  text << distribution;
  out.write_string(text.str());
}

void load_distribution(BinaryReader& in, std::normal_distribution<float>* distribution) {
  std::istringstream text(in.read_string());
  text >> *distribution;
  if (!text) in.fail("corrupt normal distribution state");
}

}  // namespace uavbench::rl
