// RtClock's accounting: a tick is late when its work ends past the next deadline; an idle
// callback that returns past the deadline only delays the next tick's start (a wake-up delay),
// and the schedule stays on its grid. A 20 ms period keeps the margins far above this machine's
// scheduling noise: these test the logic, not the timing.
#include <gtest/gtest.h>
#include <unistd.h>

#include "node/rt_clock.h"

namespace davil {
namespace {

constexpr int64_t kPeriodNs = 20000000;

TEST(RtClock, IdleOverrunIsAWakeUpDelayNotALateTick) {
  RtClock clock(kPeriodNs);
  int calls = 0;
  const int64_t start = monotonic_us();
  // The first idle call sleeps 10 ms past its timeout, so past the deadline.
  EXPECT_TRUE(clock.wait_next([&](int64_t timeout_us) { ++calls, usleep(useconds_t(timeout_us + 10000)); }));
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(clock.late_ticks(), 0);
  EXPECT_GE(clock.last_wake_delay_ns(), 9000000);
  // Same grid: the next deadline is 40 ms after the start, not 20 ms after the late return.
  EXPECT_TRUE(clock.wait_next([](int64_t timeout_us) { usleep(useconds_t(timeout_us)); }));
  const int64_t took = monotonic_us() - start;
  EXPECT_GE(took, 40000);
  EXPECT_LT(took, 48000);  // a restart from the late return would make it 50 ms
  EXPECT_EQ(clock.late_ticks(), 0);
}

TEST(RtClock, WorkPastTheDeadlineIsLateAndRestartsTheSchedule) {
  RtClock clock(kPeriodNs);
  usleep(25000);  // the tick's work overruns its 20 ms
  int calls = 0;
  EXPECT_FALSE(clock.wait_next([&](int64_t) { ++calls; }));
  EXPECT_EQ(calls, 0);  // no idling once late
  EXPECT_EQ(clock.late_ticks(), 1);
  const int64_t t0 = monotonic_us();
  EXPECT_TRUE(clock.wait_next());  // a full period from the late tick, no burst to catch up
  EXPECT_GE(monotonic_us() - t0, 15000);
  EXPECT_EQ(clock.late_ticks(), 1);
}

}  // namespace
}  // namespace davil
