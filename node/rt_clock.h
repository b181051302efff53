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
  // Like wait_next(), but spends the time until the deadline in `idle(timeout_us)` (e.g. poll a
  // socket and handle what arrives, so inputs are timestamped when they arrive rather than at
  // the next tick). Lateness is judged when the tick's work is done, before idling: an idle
  // call that returns past the deadline delays the next tick's start as a late wake-up from
  // the sleep would (last_wake_delay_ns), and the tick it follows is not late for it.
  bool wait_next(const std::function<void(int64_t timeout_us)>& idle);
  int64_t late_ticks() const { return late_; }
  // How long after its deadline the last wait_next() returned (the scheduler's share of a late
  // tick, as cyclictest measures it); 0 after a late tick, which does not sleep.
  int64_t last_wake_delay_ns() const { return wake_delay_ns_; }

 private:
  int64_t period_ns_;
  timespec next_{};
  int64_t late_ = 0;
  int64_t wake_delay_ns_ = 0;
  // Idle until this long before the deadline, then sleep: the poll timeout's slack (50 us by
  // default for normal tasks, 0 under SCHED_FIFO/RR) must not carry the wake-up past it.
  int64_t idle_margin_ns_;
};

}  // namespace davil
