#include "uavbench/eval/suite/suite_backend.hpp"

namespace uavbench {

std::vector<SuiteBackendRegistry::Entry> RegistryTraits<SuiteBackend>::builtins() {
  // Entries spelled out: GCC 12 fails on these braced without the type
  // (an internal compiler error in nothrow_spec_p).
  using Entry = SuiteBackendRegistry::Entry;
  return {
      Entry{"local", "a process pool on this machine, --jobs cells at a time", make_local_backend},
      Entry{"slurm", "one job array, a task per cell; the binary and --out must be on a filesystem the nodes share",
            make_slurm_backend},
  };
}

}  // namespace uavbench
