#pragma once

// Where a suite's cells run (docs/suites.md, "On a cluster"): a backend is given
// the cells still to run and tells the shared bookkeeping
// (cell_bookkeeping.hpp) what became of each; every backend runs a cell
// through run_suite_cell() (cell_runner.hpp), so a cell's files do not
// depend on where it ran. The backends are a table, read by `suite
// --backend` and its help: the local process pool (suite_runner.cpp) and
// the Slurm job array (slurm_backend.cpp).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "uavbench/core/registry.hpp"
#include "uavbench/eval/suite/cell_bookkeeping.hpp"
#include "uavbench/eval/suite/suite_file.hpp"

namespace uavbench {

class SuiteBackend {
 public:
  virtual ~SuiteBackend() = default;

  // How it runs the cells, for the suite's first line: "2 at a time".
  virtual std::string how(const SuiteRunOptions& options) const = 0;

  // Runs book.cells() into `out`, returning when each has ended or the
  // waiting stopped (a signal: summary.interrupted).
  virtual void run(const SuiteSpec& spec, const SuiteRunOptions& options, const std::filesystem::path& out,
                   CellBookkeeping& book, SuiteRunSummary& summary) = 0;
};

template <>
struct RegistryTraits<SuiteBackend> {
  static constexpr const char* kind = "backend";
  static std::vector<Registry<SuiteBackend>::Entry> builtins();
};

using SuiteBackendRegistry = Registry<SuiteBackend>;

std::unique_ptr<SuiteBackend> make_local_backend();  // suite_runner.cpp
std::unique_ptr<SuiteBackend> make_slurm_backend();  // slurm_backend.cpp

}  // namespace uavbench
