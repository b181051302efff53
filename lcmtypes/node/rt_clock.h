// Real-time loop clock: sleeps to absolute CLOCK_MONOTONIC deadlines so period errors do not
// accumulate, and counts ticks whose deadline had already passed when the work finished.
#pragma once
#include <cstdint>
#include <ctime>
#include <functional>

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
  // Like wait_next(), but spends the time until the deadline in `idle(timeout_us)`, which must
  // return by then (e.g. poll a socket and handle what arrives, so inputs are timestamped when
  // they arrive rather than at the next tick).
  bool wait_next(const std::function<void(int64_t timeout_us)>& idle);
  int64_t late_ticks() const { return late_; }

 private:
  int64_t period_ns_;
  timespec next_{};
  int64_t late_ = 0;
};

}  // namespace davil
