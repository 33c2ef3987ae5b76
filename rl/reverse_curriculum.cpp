#include "uavbench/rl/reverse_curriculum.hpp"

#include <algorithm>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

ReverseCurriculum::ReverseCurriculum(const Settings& settings, int states)
    : settings_(settings), states_(states), current_(std::max(0, states - 1 - settings.step)) {
  if (states < 1) throw InputError("reverse curriculum: the demonstration has no states");
  if (settings.window < 1 || settings.step < 1) throw InputError("reverse curriculum: window and step must be >= 1");
}

std::optional<int> ReverseCurriculum::start_for_episode(std::uint64_t seed, int episode) const {
  if (settings_.fraction <= 0.0 || finished()) return std::nullopt;
  std::mt19937_64 rng(seed + static_cast<std::uint64_t>(episode));
  if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) >= settings_.fraction) return std::nullopt;
  return current_;
}

void ReverseCurriculum::record(int index, bool landed) {
  if (index != current_ || current_ == 0) return;
  recent_.push_back(landed);
  if (static_cast<int>(recent_.size()) > settings_.window) recent_.pop_front();
  if (static_cast<int>(recent_.size()) < settings_.window) return;
  const auto clean = std::count(recent_.begin(), recent_.end(), true);
  if (static_cast<double>(clean) < settings_.threshold * static_cast<double>(settings_.window)) return;
  current_ = std::max(0, current_ - settings_.step);
  recent_.clear();
}

void ReverseCurriculum::save(BinaryWriter& out) const {
  out.write_u64(static_cast<std::uint64_t>(current_));
  out.write_u64(recent_.size());
  for (bool outcome : recent_) out.write_u32(outcome ? 1u : 0u);
}

void ReverseCurriculum::load(BinaryReader& in) {
  const std::uint64_t current = in.read_u64();
  if (current >= static_cast<std::uint64_t>(states_)) in.fail("corrupt training state (curriculum start)");
  current_ = static_cast<int>(current);
  const std::uint64_t count = in.read_u64();
  if (count > static_cast<std::uint64_t>(settings_.window)) in.fail("corrupt training state (curriculum window)");
  recent_.clear();
  for (std::uint64_t i = 0; i < count; ++i) recent_.push_back(in.read_u32() != 0);
}

}  // namespace uavbench::rl
