#include "uavbench/core/cell_columns.hpp"

#include <string>

namespace uavbench {

namespace {

// The names between commas, in the order given.
template <typename... Names>
std::string joined(const char* first, Names... rest) {
  return (std::string(first) + ... + (std::string(",") + rest));
}

}  // namespace

std::string CurveColumns::header(bool explores) {
  if (!explores) return joined(kEpisode, kSteps, kReturn, kSuccess, kCollided, kWallS);
  return joined(kEpisode, kSteps, kReturn, kSuccess, kCollided, kRandomStart, kWallS);
}

std::string EvalsColumns::header() { return joined(kEpisode, kReturn, kSuccess, kSteps, kCollided); }

std::string LocomotionCurveColumns::header(bool goals) {
  if (!goals) return joined(kEpisode, kSteps, kEnvSteps, kReturn, kTerminated, kMeanVelocity, kWallS);
  return joined(kEpisode, kSteps, kEnvSteps, kReturn, kTerminated, kGoal, kMeanVelocity, kWallS);
}

std::string LocomotionEvalsColumns::header(bool goals) {
  if (!goals) return joined(kEnvSteps, kEpisode, kMeanReturn, kStdReturn, kMinReturn, kMaxReturn, kMeanSteps);
  return joined(kEnvSteps, kEpisode, kMeanReturn, kStdReturn, kMinReturn, kMaxReturn, kMeanSteps, kVelocityError);
}

std::string PathColumns::header() { return joined(kT, kX, kY, kZ, kPsi, kPsiDot, kTau); }

}  // namespace uavbench
