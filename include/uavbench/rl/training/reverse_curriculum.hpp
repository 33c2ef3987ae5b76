#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "uavbench/rl/nn/binary_io.hpp"

namespace uavbench::rl {

// Starts along a demonstration, from its end backwards (Salimans & Chen
// 2018, "Learning Montezuma's Revenge from a single demonstration"): a
// fraction of the episodes start from state k of the demonstration instead
// of the scene's start. k begins `step` states before the demonstration's
// last state and moves `step` states back towards its first whenever the
// episodes flown from the current k have landed at least `threshold`
// of the time over the last `window` of them. Once k reaches 0 the
// curriculum is over: the start of the demonstration is the scene's start,
// so the learner has the whole task, and every later episode starts from
// the scene's start (and counts as one). With an exit rate, the curriculum
// also ends once the episodes flown from the scene's start land at that
// rate over the last `window` of them: the learner has the whole task
// already, and every episode kept on the demonstration is one less from the
// scene's start. With an after-fraction (ours), the curriculum keeps that
// share of the episodes on the demonstration once it is over, each from a
// uniformly drawn state of it, so that the learner keeps seeing the way
// from states beside its own line after it has the whole task.
class ReverseCurriculum {
 public:
  struct Settings {
    double fraction = 0.0;   // share of the episodes that start on the demonstration
    double threshold = 0.5;  // landing rate from the current start that moves it back
    int window = 20;         // episodes from the current start that the rate is taken over
    int step = 10;           // states moved back each time
    double exit_rate = 0.0;  // landing rate from the scene's start that ends it early; 0: only k = 0 does
    double after_fraction = 0.0;  // once finished: share of the episodes started on a uniformly drawn state
  };

  // `states`: states in the demonstration (T + 1).
  ReverseCurriculum(const Settings& settings, int states);

  // Whether episode `episode` starts on the demonstration, and from which
  // state; drawn from a generator seeded by (seed, episode), so a resumed run
  // draws the same as an uninterrupted one. Once finished(), only with an
  // after-fraction: then a state in [1, the first start] of the curriculum.
  std::optional<int> start_for_episode(std::uint64_t seed, int episode) const;

  // An episode flown from start `index` ended (landed or not).
  // Episodes from a start the curriculum has since left are not counted.
  void record(int index, bool landed);
  // An episode flown from the scene's start ended (landed or not).
  void record_from_scene_start(bool landed);

  int current_start() const { return current_; }
  int states() const { return states_; }
  bool finished() const { return current_ == 0; }
  const Settings& settings() const { return settings_; }

  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

 private:
  // Where the curriculum begins: `step` states before the demonstration's last.
  int first_start() const { return std::max(0, states_ - 1 - settings_.step); }

  Settings settings_;
  int states_;
  int current_;
  std::deque<bool> recent_;  // outcomes from the current start, newest last
  std::deque<bool> from_scene_start_;  // with an exit rate: outcomes from the scene's start, newest last
};

}  // namespace uavbench::rl
