// Real-time loop clock: sleeps to absolute CLOCK_MONOTONIC deadlines so period errors do not
// accumulate, and counts ticks whose deadline had already passed when the work finished.
#pragma once
#include <cstdint>
#include <ctime>

namespace davil {

// Monotonic time in microseconds (for latencies and staleness, never for wall-clock stamps).
int64_t monotonic_us();
// Wall-clock time in microseconds (message utime stamps, as LCM tools expect).
int64_t wall_us();

class RtClock {
 public:
  explicit RtClock(int64_t period_ns);
  // Sleeps until the next deadline. Returns false if that deadline had already passed (a late
  // tick); the schedule then restarts from now rather than bursting to catch up.
  bool wait_next();
  int64_t late_ticks() const { return late_; }

 private:
  int64_t period_ns_;
  timespec next_{};
  int64_t late_ = 0;
};

}  // namespace davil
