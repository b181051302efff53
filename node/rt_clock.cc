#include "node/rt_clock.h"

#include <sched.h>

#include <cerrno>

namespace davil {

namespace {
int64_t to_ns(const timespec& t) { return int64_t(t.tv_sec) * 1000000000LL + t.tv_nsec; }
timespec from_ns(int64_t ns) {
  timespec t;
  t.tv_sec = ns / 1000000000LL;
  t.tv_nsec = ns % 1000000000LL;
  return t;
}
}  // namespace

int64_t monotonic_us() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return to_ns(t) / 1000;
}

int64_t wall_us() {
  timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  return to_ns(t) / 1000;
}

RtClock::RtClock(int64_t period_ns)
    : period_ns_(period_ns),
      idle_margin_ns_(sched_getscheduler(0) == SCHED_FIFO || sched_getscheduler(0) == SCHED_RR ? 30000 : 200000) {
  clock_gettime(CLOCK_MONOTONIC, &next_);
}

bool RtClock::wait_next() {
  int64_t next = to_ns(next_) + period_ns_;
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (to_ns(now) > next) {
    ++late_;
    next_ = now;
    wake_delay_ns_ = 0;
    return false;
  }
  next_ = from_ns(next);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {
  }
  clock_gettime(CLOCK_MONOTONIC, &now);
  wake_delay_ns_ = to_ns(now) - next;
  return true;
}

bool RtClock::wait_next(const std::function<void(int64_t)>& idle) {
  const int64_t next = to_ns(next_) + period_ns_;
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (to_ns(now) > next) return wait_next();  // the work overran: a late tick
  while (true) {
    const int64_t left = next - to_ns(now);
    if (left <= idle_margin_ns_) break;
    idle((left - idle_margin_ns_) / 1000);
    clock_gettime(CLOCK_MONOTONIC, &now);
  }
  if (to_ns(now) >= next) {  // idle returned late: start the next tick now, on the same grid
    next_ = from_ns(next);
    wake_delay_ns_ = to_ns(now) - next;
    return true;
  }
  return wait_next();
}

}  // namespace davil
