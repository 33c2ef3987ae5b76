// Scene YAML: parse, validate, and fly the result (every number a scene
// accepts must fly to finite results).
#include <cmath>

#include "fuzz_input.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavbench;
  return fuzz::expect_value_or_input_error([&] {
    const Scene scene = parse_scene_yaml(fuzz::as_text(data, size), "fuzz.yaml");
    if (scene.max_steps() > 20000) return;  // valid but slow to fly: the reader is what is fuzzed
    const Flight flight = fly(scene, {0.1, -0.2, 0.5});
    if (!std::isfinite(flight.total_return)) std::abort();  // the scene limits promise finite returns
    parse_scene_yaml(scene_to_yaml(scene), "shown.yaml");    // what `scene show` prints loads back
  });
}
