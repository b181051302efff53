// The decision clock: the ticks on which the in-process sources and the policy_server decide,
// and what a source joining mid-episode has missed.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "policy/decision_clock.h"

namespace davil {
namespace {

TEST(DecisionClock, DecidesAtTickZeroAndEveryPeriodAfter) {
  const DecisionClock c = DecisionClock::at_rate(20);
  EXPECT_EQ(c.period_ticks, 50);
  EXPECT_TRUE(c.due(0));
  EXPECT_FALSE(c.due(1));
  EXPECT_FALSE(c.due(49));
  EXPECT_TRUE(c.due(50));
  EXPECT_TRUE(c.due(9700));
  EXPECT_EQ(DecisionClock::at_rate(3).period_ticks, 333);     // rounded to whole 1 ms ticks
  EXPECT_EQ(DecisionClock::at_rate(1000).period_ticks, 1);
}

TEST(DecisionClock, CountsTheDecisionsBeforeAJoin) {
  const DecisionClock c{50};
  EXPECT_EQ(c.decisions_before(0), 0);
  EXPECT_EQ(c.decisions_before(1), 1);   // tick 0's
  EXPECT_EQ(c.decisions_before(50), 1);  // tick 50's is still to come
  EXPECT_EQ(c.decisions_before(51), 2);
  EXPECT_EQ(c.decisions_before(4700), 94);
}

TEST(DecisionClock, RatesOutsideZeroToAThousandHertzAreRefused) {
  for (double hz : {0.0, -20.0, 1000.5, 1e9}) EXPECT_THROW(DecisionClock::at_rate(hz), std::invalid_argument) << hz;
  EXPECT_THROW(DecisionClock::at_rate(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace davil
