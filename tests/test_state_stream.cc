// StateStream: what the controller answers, what it drops quietly, and what stops the group.
#include <gtest/gtest.h>

#include "node/state_stream.h"

namespace davil {
namespace {

// Our sim's state of a tick: 1 kHz in utime, received 200 us after it was sent.
StateKey ours(int64_t tick, int64_t episode = 1) {
  const int64_t t0_us = 1000000 + episode * 100000000;  // each episode later than the last
  StateKey k;
  k.episode = episode;
  k.tick = tick;
  k.utime = t0_us + tick * 1000;
  k.values = 0x1000 + uint64_t(tick) * 7919 + uint64_t(episode);
  k.received_us = k.utime + 200;
  return k;
}

// Feeds our stream from `from` to `to`, answering each state.
void run(StateStream* s, int64_t from, int64_t to, int64_t episode = 1) {
  for (int64_t t = from; t <= to; ++t) {
    StateKey k = ours(t, episode);
    ASSERT_EQ(s->classify(k), StateVerdict::kNext) << "tick " << t;
    s->accept(k);
  }
}

TEST(StateStream, ACorruptedCopyOfARepublishIsNotTheNextState) {
  // A lockstep sim waiting on tick 40 republishes it every 50 ms with a fresh utime. A copy of a
  // republish with its episode or tick bytes flipped carries a real, recent utime: it must not
  // pass for a new episode or a later tick.
  StateStream s;
  run(&s, 0, 40, 0);  // start-up states (episode 0)
  StateKey again = ours(40, 0);
  for (int i = 1; i <= 10; ++i) {
    again.utime = ours(40, 0).utime + i * 50000;
    again.received_us = again.utime + 200;
    ASSERT_EQ(s.classify(again), StateVerdict::kRepublished);
  }
  StateKey renamed = again;  // episode 0 -> 44
  renamed.episode = 44;
  renamed.received_us += 3000;
  EXPECT_EQ(s.classify(renamed), StateVerdict::kImplausible);
  StateKey ahead = again;  // tick 40 -> 296
  ahead.tick = 296;
  ahead.received_us += 3000;
  EXPECT_EQ(s.classify(ahead), StateVerdict::kImplausible);
  // The real next state (later than the last republish) still is.
  StateKey next = ours(41, 0);
  next.utime = again.utime + 1000;
  next.received_us = next.utime + 200;
  EXPECT_EQ(s.classify(next), StateVerdict::kNext);
}

TEST(StateStream, ReplaysAndRepublishesAreDroppedQuietly) {
  StateStream s;
  run(&s, 0, 3000);
  StateKey again = ours(3000);
  again.utime += 50000;  // a lockstep republish: same tick and values, a later utime
  again.received_us += 50000;
  EXPECT_EQ(s.classify(again), StateVerdict::kRepublished);
  for (int i = 0; i < 5000; ++i) {  // a flood of our own earlier packets, byte for byte, received now
    StateKey r = ours(1 + i % 2999);
    r.received_us = ours(3000).received_us + i;
    EXPECT_EQ(s.classify(r), StateVerdict::kReplayed);
  }
  EXPECT_FALSE(s.second_publisher());
  EXPECT_EQ(s.replayed(), 5001);
  for (int64_t t = 3001; t <= 3100; ++t) {  // and the stream goes on, after the republish
    StateKey k = ours(t);
    k.utime += 50000;
    k.received_us += 50000;
    ASSERT_EQ(s.classify(k), StateVerdict::kNext) << "tick " << t;
    s.accept(k);
  }
}

TEST(StateStream, AStallThenABurstThenAJumpToThePresentIsOurStream) {
  // The controller is stopped for 300 ms: the states queued in its socket arrive at once, late,
  // then the stream jumps ~300 ticks to the present. The publisher's clock says that is right.
  StateStream s;
  run(&s, 0, 6000);
  const int64_t resumed = ours(6000).received_us + 300000;
  for (int64_t t = 6001; t <= 6030; ++t) {  // the burst
    StateKey k = ours(t);
    k.received_us = resumed + (t - 6001) * 5;
    ASSERT_EQ(s.classify(k), StateVerdict::kNext);
    s.accept(k);
  }
  StateKey now = ours(6300);
  EXPECT_EQ(s.classify(now), StateVerdict::kNext);
  s.accept(now);
  EXPECT_FALSE(s.second_publisher());
  EXPECT_EQ(s.implausible(), 0);
}

TEST(StateStream, AJumpTheClockDoesNotAllowIsRefusedEvenWithAForgedFutureUtime) {
  StateStream s;
  run(&s, 0, 1000);
  StateKey ahead = ours(1400);
  ahead.utime = ours(1001).utime;  // 400 ticks on in 1 ms of the publisher's time
  EXPECT_EQ(s.classify(ahead), StateVerdict::kImplausible);
  StateKey forged = ours(1400);  // utime says 400 ms later, but it arrived 1 ms later
  forged.received_us = ours(1001).received_us;
  EXPECT_EQ(s.classify(forged), StateVerdict::kImplausible);
  StateKey old_copy = ours(1001);  // the next tick, but the publisher's clock went back
  old_copy.utime = ours(990).utime;
  EXPECT_EQ(s.classify(old_copy), StateVerdict::kImplausible);
  StateKey later_episode = ours(5, 9);  // a new episode claimed by a copy sent before our head
  later_episode.utime = ours(900).utime;
  EXPECT_EQ(s.classify(later_episode), StateVerdict::kImplausible);
  EXPECT_FALSE(s.second_publisher());
  run(&s, 1001, 1010);
}

// The publisher's wall clock steps (NTP, a VM resumed) mid-episode: its utime jumps against
// our receive clock while its ticks go on one by one. Before, every later state was refused
// (ahead of its clock, or from the future) and the controller never answered again: a real-time
// episode stalled with the sim in fallback. After kReanchorChain states the stream goes on and
// the offset is learned again, so a forged future utime is still refused afterwards.
TEST(StateStream, TheStreamGoesOnAfterThePublishersClockSteps) {
  for (int64_t step_us : {int64_t(50000), int64_t(1000000), int64_t(-50000), int64_t(-1000000), int64_t(3600000000LL)}) {
    StateStream s;
    run(&s, 0, 3000);
    auto stepped = [&](int64_t t) {
      StateKey k = ours(t);
      k.utime += step_us;  // received when it would have been: only the sender's clock moved
      return k;
    };
    for (int64_t t = 3001; t < 3001 + StateStream::kReanchorChain - 1; ++t)
      EXPECT_NE(s.classify(stepped(t)), StateVerdict::kNext) << "step " << step_us << " tick " << t;
    StateKey k = stepped(3000 + StateStream::kReanchorChain);
    ASSERT_EQ(s.classify(k), StateVerdict::kNext) << "step " << step_us;
    s.accept(k);
    EXPECT_EQ(s.clock_steps(), 1);
    EXPECT_NEAR(double(s.last_clock_step_us()), double(step_us), 1.0);
    for (int64_t t = k.tick + 1; t <= 4000; ++t) {
      StateKey n = stepped(t);
      ASSERT_EQ(s.classify(n), StateVerdict::kNext) << "step " << step_us << " tick " << t;
      s.accept(n);
    }
    StateKey forged = stepped(4400);  // 400 ticks on by a utime 400 ms later, received 1 ms later
    forged.received_us = stepped(4001).received_us;
    EXPECT_EQ(s.classify(forged), StateVerdict::kImplausible) << "step " << step_us;
    EXPECT_FALSE(s.second_publisher()) << "step " << step_us << ": " << s.evidence();
    // The next episode starts on the new clock.
    StateKey e2 = ours(0, 2);
    e2.utime += step_us;
    EXPECT_EQ(s.classify(e2), StateVerdict::kNext) << "step " << step_us;
  }
}

// In lockstep the sim publishes the next tick once and then republishes it every 50 ms while it
// waits: after a step of its clock the chain is made of those republishes (250 ms), and the
// episode goes on. A step at an episode's start is learned from its first ticks as well.
TEST(StateStream, ALockstepPublisherWaitingOnAStateAfterItsClockSteppedIsAnsweredWithin250ms) {
  StateStream s;
  run(&s, 0, 500);
  StateKey k = ours(501);
  k.utime -= 2000000;
  int copies = 0;
  StateVerdict v = s.classify(k);
  while (v != StateVerdict::kNext && copies < 20) {
    k.utime += 50000;
    k.received_us += 50000;
    v = s.classify(k);
    ++copies;
  }
  EXPECT_EQ(v, StateVerdict::kNext);
  EXPECT_EQ(copies, StateStream::kReanchorChain - 1);
  s.accept(k);
  StateKey e2 = ours(0, 2);
  e2.utime = k.utime - 5000000;  // the clock steps back again, before the next episode
  e2.received_us = k.received_us + 1000;
  StateVerdict v2 = s.classify(e2);
  for (int64_t t = 1; t < StateStream::kReanchorChain; ++t) {
    EXPECT_NE(v2, StateVerdict::kNext);
    e2.tick = t;
    e2.values += 1;
    e2.utime += 1000;
    e2.received_us += 1000;
    v2 = s.classify(e2);
  }
  EXPECT_EQ(v2, StateVerdict::kNext);
  EXPECT_FALSE(s.second_publisher());
}

// What a clock step looks like, forged: copies ahead of the head with future utimes while our
// stream goes on (each of ours breaks their chain), or far ahead of where our clock says the
// stream is. Neither is ever the next state.
TEST(StateStream, ForgedStepsNeverCaptureTheStream) {
  StateStream s;
  run(&s, 0, 1000);
  for (int64_t t = 1001; t <= 1100; ++t) {
    for (int i = 0; i < 3; ++i) {  // three forged states between two of ours
      StateKey f = ours(t + 1 + i);
      f.utime += 3000000 + i;
      f.values ^= 0x55;
      EXPECT_NE(s.classify(f), StateVerdict::kNext) << "tick " << t;
    }
    StateKey k = ours(t);
    ASSERT_EQ(s.classify(k), StateVerdict::kNext) << "tick " << t;
    s.accept(k);
  }
  // Far ahead: 2000 ticks on, received 1 ms after the head, ten of them in a row.
  for (int i = 0; i < 10; ++i) {
    StateKey f = ours(3100 + i);
    f.utime += 2000000;
    f.received_us = ours(1101).received_us + i * 1000;
    EXPECT_NE(s.classify(f), StateVerdict::kNext) << i;
  }
  EXPECT_EQ(s.clock_steps(), 0);
  run(&s, 1101, 1110);
}

TEST(StateStream, CorruptedCopiesNeverStopTheGroup) {
  // Copies of our packets with flipped bytes: same tick, other values; or other ticks. Old by the
  // publisher's clock: counted and dropped, however many.
  StateStream s;
  run(&s, 0, 4000);
  for (int i = 0; i < 20000; ++i) {
    StateKey c = ours(1000 + i % 2000);
    c.values ^= 1u << (i % 32);
    if (i % 3 == 0) c.tick += i % 50;
    c.received_us = ours(4000).received_us + 10;
    EXPECT_NE(s.classify(c), StateVerdict::kNext);
  }
  EXPECT_FALSE(s.second_publisher());
  EXPECT_GT(s.contradicting(), 0);
}

TEST(StateStream, TheSameTickWithOtherValuesFromALivePublisherStopsTheGroup) {
  // A second live sim that runs in step with ours: each tick arrives twice, now, once with
  // other values. After kLiveChain such ticks it is a second publisher.
  StateStream s;
  run(&s, 0, 100);
  for (int64_t t = 101; t < 101 + StateStream::kLiveChain; ++t) {
    StateKey k = ours(t);
    ASSERT_EQ(s.classify(k), StateVerdict::kNext);
    s.accept(k);
    StateKey other = k;
    other.values ^= 0xabcdef;
    other.received_us += 30;
    EXPECT_EQ(s.classify(other), StateVerdict::kStale);
  }
  EXPECT_TRUE(s.second_publisher());
  EXPECT_NE(s.evidence().find("the same tick with other values"), std::string::npos) << s.evidence();
}

TEST(StateStream, ASecondLiveStreamBehindOrAheadStopsTheGroup) {
  for (int64_t offset : {-2500, 700}) {
    StateStream s;
    run(&s, 0, 3000);
    int64_t t = 3001;
    for (int i = 0; i < StateStream::kLiveChain; ++i, ++t) {
      StateKey k = ours(t);
      s.classify(k);
      s.accept(k);
      StateKey other = ours(t + offset, offset < 0 ? 0 : 1);  // an idle sim in episode 0, or one started earlier
      other.utime = k.utime + 10;
      other.received_us = k.received_us + 10;
      other.values = 0x77 + uint64_t(i);
      EXPECT_NE(s.classify(other), StateVerdict::kNext);
    }
    EXPECT_TRUE(s.second_publisher()) << "offset " << offset;
  }
}

TEST(StateStream, ADeterministicDuplicateRepeatingOurHistoryIsHarmless) {
  // A second sim started later in the same idle episode replays our exact states: same values.
  StateStream s;
  run(&s, 0, 2000, 0);
  run(&s, 0, 500, 1);
  for (int64_t t = 0; t < 1000; ++t) {
    StateKey dup = ours(t, 0);
    dup.utime = ours(500, 1).utime + t;
    dup.received_us = dup.utime + 200;
    EXPECT_EQ(s.classify(dup), StateVerdict::kReplayed);
  }
  EXPECT_FALSE(s.second_publisher());
}

}  // namespace
}  // namespace davil

// The policy_server's check of the main bus' state spacing (a fast bus leaves every 10th).
#include "policy_server/state_spacing.h"

TEST(StateSpacing, TenthStatesRefuseA25TickPeriodAndAllowMultiplesOfTen) {
  davil::StateSpacing s;
  for (int64_t t = 0; t <= 40; t += 10) s.observe(3, t);
  EXPECT_EQ(s.step(), 0);  // four gaps: not yet known
  s.observe(3, 50);
  EXPECT_EQ(s.step(), 10);
  EXPECT_TRUE(s.misses(25));   // 40 Hz
  EXPECT_FALSE(s.misses(50));  // 20 Hz
  EXPECT_FALSE(s.misses(20));  // 50 Hz
}

TEST(StateSpacing, AFullRateBusWithLostPacketsIsNotDecimated) {
  davil::StateSpacing s;
  int64_t t = 0;
  for (int i = 0; i < 2000; ++i) {
    t += (i % 7 == 3) ? 2 + i % 3 : 1;  // now and then one or two states lost
    s.observe(1, t);
  }
  EXPECT_FALSE(s.misses(25));
  EXPECT_EQ(s.step(), 1);
  // A new episode starts over; ticks only go forward within one.
  s.observe(2, 0);
  for (int64_t k = 10; k <= 30; k += 10) s.observe(2, k);
  EXPECT_EQ(s.step(), 1);  // three gaps of 10 do not yet override what was known
}

#include "node/health_silence.h"

TEST(HealthSilence, QuietFor5PeriodsIsReportedOnceAndItsReturnWithTheGap) {
  davil::HealthSilence s;
  s.heard("controller", -100000);
  s.heard("trajectory", -100000);
  s.heard("controller", 0);
  s.heard("trajectory", 0);
  for (int64_t t = 100000; t <= 2000000; t += 100000) {
    s.heard("controller", t);
    if (t <= 400000) s.heard("trajectory", t);
    auto c = s.changes(t);
    if (t == 1000000) {  // 600 ms after trajectory's last HEALTH
      ASSERT_EQ(c.size(), 1u);
      EXPECT_EQ(c[0].process, "trajectory");
      EXPECT_TRUE(c[0].silent);
    } else {
      EXPECT_TRUE(c.empty()) << t;
    }
  }
  s.heard("trajectory", 2300000);
  auto back = s.changes(2300000);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_FALSE(back[0].silent);
  EXPECT_EQ(back[0].silent_us, 1900000);
}

TEST(HealthSilence, MadeUpProcessNamesCannotGrowIt) {
  davil::HealthSilence s;
  for (int t = 0; t < 2; ++t)
    for (int i = 0; i < 1000; ++i) s.heard("p" + std::to_string(i % 40), t * 100000 + i);
  EXPECT_EQ(s.changes(10000000).size(), davil::HealthSilence::kMaxProcesses);
}

TEST(HealthSilence, ANameHeardOnceIsNotWatched) {
  // A flood of corrupted copies: each made-up name once, among a real process's heartbeats. The
  // real process starts late (a restarted policy_server) and is still watched.
  davil::HealthSilence s;
  int64_t t = 0;
  for (int i = 0; i < 5000; ++i, t += 1000) {
    s.heard("sim_se" + std::to_string(i) + "ver", t);
    if (i >= 3000 && i % 100 == 0) s.heard("policy_server", t);
    auto c = s.changes(t);
    EXPECT_TRUE(c.empty()) << t << " " << (c.empty() ? "" : c[0].process);
  }
  auto quiet = s.changes(t + 600000);
  ASSERT_EQ(quiet.size(), 1u);
  EXPECT_EQ(quiet[0].process, "policy_server");
  EXPECT_TRUE(quiet[0].silent);
}
