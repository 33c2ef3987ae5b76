// Path CSV (also what --actions and --demonstrations read): read it and
// replay it in env2 when it has env2's sampling.
#include "fuzz_input.hpp"
#include "uavbench/env/path.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavbench;
  static const Scene scene = load_scene("env2");
  return fuzz::expect_value_or_input_error([&] {
    const Path path = read_path_csv(fuzz::scratch_file(fuzz::as_text(data, size), "path.csv"));
    check_path_for_scene(path, scene, "path.csv");
    replay(scene, path);
  });
}
