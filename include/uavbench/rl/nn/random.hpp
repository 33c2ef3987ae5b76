#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "uavbench/rl/nn/binary_io.hpp"

namespace uavbench::rl {

// Independent streams from one run seed (docs/conventions.md, "One seed, one
// generator per consumer"): each consumer gets its own generator, so adding a
// draw in one place never shifts the numbers of another.
enum class RandomStream : std::uint64_t {
  kNetworkInit = 1,
  kAgentNoise = 2,
  kReplaySampling = 3,
  kHindsightGoals = 4,
  kWarmupActions = 5,
  kEpisodeStarts = 6,
  kExploringStarts = 7,
  kDemonstrationStarts = 8,    // which episodes start on a demonstration (reverse curriculum)
  kDemonstrationPlanner = 9,   // the seed of a `planner:NAME` demonstration
  kEvaluationEpisodes = 10,    // MuJoCo: the reset noise of the evaluation episodes (the same at every evaluation)
  kVelocityGoals = 11,         // MuJoCo velocity goals: each training episode's target velocity
  kDemonstrationStartJitter = 12,  // the offsets of a start on a demonstration (demo_start_jitter)
  kDemonstrationEntries = 13,      // a library: which entry an episode started on a demonstration draws
  kTeacherStates = 14,             // DAgger: which visited state of an episode the teacher answers from
  kTeacherPlanner = 15,            // DAgger: the teacher's seed for that answer
};

std::uint64_t derive_seed(std::uint64_t seed, RandomStream stream);
inline std::mt19937_64 make_generator(std::uint64_t seed, RandomStream stream) {
  return std::mt19937_64(derive_seed(seed, stream));
}

// A generator's full state, for resuming a run bit for bit.
void save_generator(BinaryWriter& out, const std::mt19937_64& generator);
void load_generator(BinaryReader& in, std::mt19937_64* generator);

// A normal distribution's state: it draws values in pairs and keeps the
// second for the next call, so resuming exactly needs it as well as the
// generator's.
void save_distribution(BinaryWriter& out, const std::normal_distribution<float>& distribution);
void load_distribution(BinaryReader& in, std::normal_distribution<float>* distribution);

}  // namespace uavbench::rl
