// Vehicle YAML: parse and validate; what is shown loads back.
#include "fuzz_input.hpp"
#include "uavbench/eval/tracking/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavbench;
  return fuzz::expect_value_or_input_error([&] {
    const eval::VehicleConfig config = eval::parse_vehicle_yaml(fuzz::as_text(data, size), "fuzz.yaml");
    eval::parse_vehicle_yaml(eval::vehicle_to_yaml(config), "shown.yaml");
  });
}
