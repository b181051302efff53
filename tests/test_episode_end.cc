// The episode tool's end of an episode (episode/episode_end.h): corrupted copies of the
// controller's statuses neither end the episode early nor keep it from ending.
#include <gtest/gtest.h>

#include <davil/controller_status_t.hpp>

#include "episode/episode_end.h"
#include "node/rt_clock.h"
#include "trajectory/plan.h"

namespace davil {
namespace {

controller_status_t status(int64_t tick, int64_t utime, int stage, int64_t episode = 1) {
  controller_status_t s{};
  s.tick = tick;
  s.utime = utime;
  s.stage = int8_t(stage);
  s.episode = episode;
  s.tracking_error = 0.001 * double(tick);
  return s;
}

TEST(EpisodeEnd, TwoDoneStatusesInARowEndIt) {
  const int64_t t0 = wall_us() - 10000000;
  EpisodeEnd e(1);
  e.offer(status(100, t0, kPick));
  e.offer(status(9700, t0 + 9600000, kDone));
  EXPECT_FALSE(e.done());
  e.offer(status(9800, t0 + 9700000, kDone));
  EXPECT_TRUE(e.done());
  EXPECT_EQ(e.last().tick, 9800);
  EXPECT_EQ(e.statuses(), 3);
}

TEST(EpisodeEnd, AFarTickDoesNotKeepItFromEnding) {
  // The failure this replaced: a copy with its tick flipped far ahead and its utime flipped into
  // the allowed future was taken as the newest; every real status after it had a lower tick.
  const int64_t now = wall_us();
  EpisodeEnd e(1);
  e.offer(status(100, now - 9000000, kPick));
  e.offer(status(int64_t(1) << 40, now - 8000000, kPick));  // corrupted copy, utime still the past
  e.offer(status(9700, now - 100000, kDone));
  e.offer(status(9800, now - 1, kDone));
  EXPECT_TRUE(e.done());
}

TEST(EpisodeEnd, ACorruptedDoneDoesNotEndItEarly) {
  const int64_t now = wall_us();
  EpisodeEnd e(1);
  e.offer(status(1000, now - 5000000, kPick));
  e.offer(status(1100, now + 500000, kDone));  // stage, tick and utime flipped: taken as newest
  EXPECT_FALSE(e.done());
  e.offer(status(1100, now - 4900000, kPick));  // real ones are held off...
  EXPECT_FALSE(e.done());
  e.offer(status(1200, now + 600000, kPick));  // ...until the clock passes it: not done
  EXPECT_FALSE(e.done());
  e.offer(status(1300, now + 700000, kDone));
  EXPECT_FALSE(e.done());
  e.offer(status(1400, now + 800000, kDone));
  EXPECT_TRUE(e.done());
}

TEST(EpisodeEnd, ReplaysOtherEpisodesAndTheFarFutureAreIgnored) {
  const int64_t now = wall_us();
  EpisodeEnd e(2);
  e.offer(status(9800, now - 1000, kDone, 1));  // the previous episode's
  e.offer(status(9900, now - 900, kDone, 1));
  EXPECT_EQ(e.statuses(), 0);
  e.offer(status(10, now + 60000000, kPick, 2));  // a minute ahead: a flipped high byte
  EXPECT_EQ(e.statuses(), 0);
  e.offer(status(10, now - 800, kPick, 2));
  e.offer(status(10, now - 800, kPick, 2));  // byte-identical replay
  EXPECT_EQ(e.statuses(), 1);
}

}  // namespace
}  // namespace davil
