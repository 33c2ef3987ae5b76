#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavbench/env/scene.hpp"
#include "uavbench/planners/planner.hpp"
#include "uavbench/rl/training/demonstration.hpp"
#include "uavbench/rl/training/trainer.hpp"

namespace uavbench {

// Makes the demonstration `spec` names (`--demonstrations`, a suite
// learner's `demonstrations:`; docs/learners.md, "Demonstrations") for a
// run on `scene` with seed `run_seed`:
//   FILE                    read_path_csv(FILE); InputError with one line
//                           when the file is not a path
//   planner:NAME[:SECONDS][:KEY=VALUE]...
//                           the registry's planner NAME with its default
//                           settings changed by each KEY=VALUE, run on
//                           `scene` for SECONDS (default
//                           kDefaultDemonstrationSeconds) with seed
//                           demonstration_planner_seed(run_seed); InputError
//                           when it finds no path
// This room sees both sides, so the learner gets only the Path and a record
// of where it came from (docs/layout.md).
// The planner `source` names, with its KEY=VALUE settings applied;
// InputError for an unknown planner, setting or value.
std::unique_ptr<Planner> make_demonstration_planner(const rl::DemonstrationSource& source);

rl::DemonstrationInput make_demonstration(const std::string& spec, const Scene& scene, std::uint64_t run_seed);

// What `spec` hands the learner: make_demonstration()'s one input, or for
//   library:DIR             one input per clean entry of the library in DIR
//                           (read_library_demonstrations(): its manifest
//                           must name `scene`), in the order of their
//                           indices, each with its query's goal, its teacher
//                           (the manifest's) and what it cost the teacher
std::vector<rl::DemonstrationInput> make_demonstrations(const std::string& spec, const Scene& scene,
                                                        std::uint64_t run_seed);

// The DAgger teacher of `train` (demo_dagger_teacher): a DemonstrationTeacher
// of `spec` (a `uavbench demos --teacher` spec, checked now: InputError)
// answering Query{from, goal} on `scene`, its warm-start files in a scratch
// directory of its own that goes with it.
rl::StateTeacher make_state_teacher(const std::string& spec, const Scene& scene);

// The planner's seed: derive_seed(run_seed, RandomStream::kDemonstrationPlanner).
std::uint64_t demonstration_planner_seed(std::uint64_t run_seed);

}  // namespace uavbench
