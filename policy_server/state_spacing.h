// The tick spacing of the states this bus carries. With a fast bus (sim_server --fast-url) the
// main bus gets only every 10th state; a decision period that is not a multiple of that spacing
// would then silently decide at another rate than in process (40 Hz: every 50 ticks, not 25).
// The spacing counts as known after kRuns equal gaps in a row, so a lost packet or two on a
// full-rate bus does not pass for decimation.
#pragma once
#include <cstdint>

namespace davil {

class StateSpacing {
 public:
  static constexpr int kRuns = 5;
  // Consecutive accepted ticks of one episode; a new episode starts over.
  void observe(int64_t episode, int64_t tick) {
    if (episode != episode_ || tick <= last_) {
      episode_ = episode, last_ = tick, gap_ = 0, runs_ = 0;
      return;
    }
    const int64_t gap = tick - last_;
    last_ = tick;
    runs_ = gap == gap_ ? runs_ + 1 : 1;
    gap_ = gap;
    if (runs_ >= kRuns) step_ = gap_;
  }
  // 0 until known.
  int64_t step() const { return step_; }
  // True once the spacing is known and a decision every period_ticks cannot land on it.
  bool misses(int64_t period_ticks) const { return step_ > 1 && period_ticks % step_ != 0; }

 private:
  int64_t episode_ = -1, last_ = -1, gap_ = 0, step_ = 0;
  int runs_ = 0;
};

}  // namespace davil
