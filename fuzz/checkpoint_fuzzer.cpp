// Checkpoints: a policy file as a whole (magic, version, checksum), and its
// payload past the checksum, where a mutated byte reaches the network
// shapes and weights a reader must refuse rather than trust.
#include "fuzz_input.hpp"
#include "uavbench/rl/nn/binary_io.hpp"
#include "uavbench/rl/training/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavbench;
  const std::string bytes = fuzz::as_text(data, size);
  fuzz::expect_value_or_input_error([&] { rl::load_policy_file(fuzz::scratch_file(bytes, "policy.bin")); });
  return fuzz::expect_value_or_input_error([&] {
    rl::BinaryReader in(bytes.data(), bytes.size(), "payload");
    rl::read_policy(in);
  });
}
