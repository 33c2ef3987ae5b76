// Settings files (train --config, plan --config): read them.
#include "fuzz_input.hpp"
#include "uavbench/core/settings_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavbench;
  return fuzz::expect_value_or_input_error(
      [&] { read_settings_yaml(fuzz::scratch_file(fuzz::as_text(data, size), "settings.yaml")); });
}
