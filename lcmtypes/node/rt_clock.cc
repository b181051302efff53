#include "node/rt_clock.h"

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

RtClock::RtClock(int64_t period_ns) : period_ns_(period_ns) {
  clock_gettime(CLOCK_MONOTONIC, &next_);
}

bool RtClock::wait_next() {
  int64_t next = to_ns(next_) + period_ns_;
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (to_ns(now) > next) {
    ++late_;
    next_ = now;
    return false;
  }
  next_ = from_ns(next);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {
  }
  return true;
}

bool RtClock::wait_next(const std::function<void(int64_t)>& idle) {
  int64_t next = to_ns(next_) + period_ns_;
  while (true) {
    timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    int64_t left = next - to_ns(now);
    // Keep the last 200 us for clock_nanosleep: poll-style waits overshoot by the timer slack.
    if (left <= 200000) break;
    idle((left - 200000) / 1000);
  }
  return wait_next();
}

}  // namespace davil
