// Suite YAML: read it and name its cells (directory names must stay inside cells/).
#include "fuzz_input.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavbench;
  return fuzz::expect_value_or_input_error([&] {
    const SuiteSpec spec = load_suite(fuzz::scratch_file(fuzz::as_text(data, size), "suite.yaml"));
    for (const SuiteCell& cell : suite_cells(spec)) {
      if (cell.dir.find("..") != std::string::npos) std::abort();
    }
  });
}
