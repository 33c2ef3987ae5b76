#include "uavbench/rl/training/reverse_curriculum.hpp"

#include <algorithm>
#include <cmath>

#include "uavbench/core/error.hpp"

namespace uavbench::rl {

ReverseCurriculum::ReverseCurriculum(const Settings& settings, int states)
    : settings_(settings), states_(states), current_(first_start()) {
  if (states < 1) throw InputError("reverse curriculum: the demonstration has no states");
  if (settings.window < 1 || settings.step < 1) throw InputError("reverse curriculum: window and step must be >= 1");
}

namespace {

// Appends `landed` to a window of at most `size` outcomes; whether the full
// window has landed at least `rate` of the time.
bool push_and_reached(std::deque<bool>& window, bool landed, int size, double rate) {
  window.push_back(landed);
  if (static_cast<int>(window.size()) > size) window.pop_front();
  if (static_cast<int>(window.size()) < size) return false;
  const auto landings = std::count(window.begin(), window.end(), true);
  // The landings needed, rounded up; the tolerance keeps a product such as
  // 0.07 * 100 = 7.000000000000001 from asking for 8.
  return static_cast<double>(landings) >= std::ceil(rate * static_cast<double>(size) - 1e-9);
}

void save_window(BinaryWriter& out, const std::deque<bool>& window) {
  out.write_u64(window.size());
  for (bool outcome : window) out.write_u32(outcome ? 1u : 0u);
}

void load_window(BinaryReader& in, int size, std::deque<bool>* window) {
  const std::uint64_t count = in.read_u64();
  if (count > static_cast<std::uint64_t>(size)) in.fail("corrupt training state (curriculum window)");
  window->clear();
  for (std::uint64_t i = 0; i < count; ++i) window->push_back(in.read_u32() != 0);
}

}  // namespace

std::optional<int> ReverseCurriculum::start_for_episode(std::uint64_t seed, int episode) const {
  const double fraction = finished() ? settings_.after_fraction : settings_.fraction;
  if (fraction <= 0.0) return std::nullopt;
  std::mt19937_64 rng(seed + static_cast<std::uint64_t>(episode));
  if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) >= fraction) return std::nullopt;
  if (!finished()) return current_;
  // After the curriculum: anywhere from just past the scene's start to where
  // the curriculum began (the states after it land within one step).
  if (states_ < 2) return std::nullopt;
  return std::uniform_int_distribution<int>(1, std::max(1, first_start()))(rng);
}

void ReverseCurriculum::record(int index, bool landed) {
  if (index != current_ || current_ == 0) return;
  if (!push_and_reached(recent_, landed, settings_.window, settings_.threshold)) return;
  current_ = std::max(0, current_ - settings_.step);
  recent_.clear();
}

void ReverseCurriculum::record_from_scene_start(bool landed) {
  if (settings_.exit_rate <= 0.0 || finished()) return;
  if (!push_and_reached(from_scene_start_, landed, settings_.window, settings_.exit_rate)) return;
  current_ = 0;
  recent_.clear();
}

void ReverseCurriculum::save(BinaryWriter& out) const {
  out.write_u64(static_cast<std::uint64_t>(current_));
  save_window(out, recent_);
  // Only with an exit rate, so that the files of runs without one are unchanged.
  if (settings_.exit_rate > 0.0) save_window(out, from_scene_start_);
}

void ReverseCurriculum::load(BinaryReader& in) {
  const std::uint64_t current = in.read_u64();
  if (current >= static_cast<std::uint64_t>(states_)) in.fail("corrupt training state (curriculum start)");
  current_ = static_cast<int>(current);
  load_window(in, settings_.window, &recent_);
  from_scene_start_.clear();
  if (settings_.exit_rate > 0.0) load_window(in, settings_.window, &from_scene_start_);
}

}  // namespace uavbench::rl
