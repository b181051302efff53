// The braking bound on one joint modelled as the bound assumes it: its acceleration can change
// by at most jerk * dt a tick and brake at most at decel. Driven each tick as hard toward its
// limit as the bound allows, it must stay within position and velocity limits, and the bound
// must always be reachable from the last acceleration (the invariance the QP relies on).
#include "controller/braking_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace davil {
namespace {

constexpr double kDt = 0.001;

// Over leads: one tick (the paper's velocity row) and the QP's default (velocity_lead).
class BrakingBoundLead : public ::testing::TestWithParam<double> {};

TEST_P(BrakingBoundLead, AJointDrivenAlongItsBoundKeepsItsLimitsAndCanAlwaysFollowIt) {
  const double lead = GetParam();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jerk(100, 5000), decel(1, 20), vmax(1, 3), room(0.02, 2), v0(-1, 1);
  double worst_q = -1e9, worst_v = -1e9, worst_gap = -1e9, closest = 1e9;
  for (int trial = 0; trial < 300; ++trial) {
    const BrakingCapacity c{jerk(rng), decel(rng)};
    const double qd_max = vmax(rng), q_max = room(rng), q_min = -2;
    double q = 0, qd = std::clamp(v0(rng), -qd_max, qd_max) * 0.1, a = 0;
    for (int k = 0; k < 3000; ++k) {
      const double hi = braking_upper_bound(q, qd, q_max, qd_max, c, kDt, lead);
      const double lo = braking_lower_bound(q, qd, q_min, qd_max, c, kDt, lead);
      ASSERT_LE(lo, hi) << "trial " << trial << " tick " << k;
      // As hard toward q_max as the bound and the joint allow.
      const double next = std::clamp(hi, std::max(a - c.jerk * kDt, -c.decel), std::min(a + c.jerk * kDt, c.decel));
      worst_gap = std::max(worst_gap, next - hi);
      q += qd * kDt + 0.5 * next * kDt * kDt;
      qd += next * kDt;
      a = next;
      worst_q = std::max(worst_q, q - q_max);
      worst_v = std::max(worst_v, std::abs(qd) / qd_max - 1);
      closest = std::min(closest, q_max - q);
    }
  }
  std::printf("worst: q %.2e past, qd %.2e of its limit, applied above the bound by %.2e rad/s^2; closest %.2e\n",
              worst_q, worst_v, worst_gap, closest);
  EXPECT_LT(worst_q, 1e-12);
  EXPECT_LT(worst_v, 1e-12);
  EXPECT_LT(worst_gap, 1e-6);  // the bound never fell faster than the joint could follow
  EXPECT_LT(closest, 1e-4);    // and the joint did come up to its limit: the bound is not timid
}

INSTANTIATE_TEST_SUITE_P(OneTickAndTheQpsLead, BrakingBoundLead, ::testing::Values(0.0, 0.01));

TEST(BrakingBound, ALeadDividesTheBoundsResponseToVelocityNoiseAtTheSpeedLimit) {
  // A joint riding its speed limit, its reported qd off by the real condition's noise (0.01
  // rad/s): the bound moves by noise / lead, ~10 rad/s^2 a tick with the paper's one tick.
  const BrakingCapacity c{4700, 50};  // the Panda's wrist at the QP's share (1 Nm a tick, M_jj 0.107)
  const double qd_max = 2.61, noise = 0.01;
  for (double lead : {0.0, 0.01}) {
    const double at = braking_upper_bound(0, qd_max, 100, qd_max, c, kDt, lead);
    const double above = braking_upper_bound(0, qd_max + noise, 100, qd_max, c, kDt, lead);
    const double below = braking_upper_bound(0, qd_max - noise, 100, qd_max, c, kDt, lead);
    EXPECT_NEAR(at, 0.0, 1e-12);
    EXPECT_NEAR(above, -noise / std::max(kDt, lead), 1e-9);  // past the limit: back over the lead
    EXPECT_GT(below, 0.0);
    EXPECT_LT(below, noise / std::max(kDt, lead) + 1e-9);  // the stop from below is no steeper
  }
  // Far from the speed limit a lead costs some acceleration, never more than jerk * lead.
  const double room = 1.0;
  const double one_tick = braking_upper_bound(0, qd_max - room, 100, qd_max, c, kDt);
  const double led = braking_upper_bound(0, qd_max - room, 100, qd_max, c, kDt, 0.01);
  EXPECT_LT(led, one_tick);
  EXPECT_GT(led, one_tick - c.jerk * 0.01);
}

TEST(BrakingBound, FarFromThePositionLimitItIsTheVelocityStop) {
  // a dt + a^2 / 2j = room: the acceleration that, ramped down at the jerk, just reaches qd_max.
  const BrakingCapacity c{1000, 10};
  const double qd = 0.5, qd_max = 2.0, room = qd_max - qd;
  const double a = braking_upper_bound(0, qd, 100, qd_max, c, kDt);
  EXPECT_NEAR(a * kDt + a * a / (2 * c.jerk), room, 1e-12);
  // Above the velocity limit it asks for the whole excess back in one tick.
  EXPECT_NEAR(braking_upper_bound(0, 2.5, 100, qd_max, c, kDt), -0.5 / kDt, 1e-9);
  // The lower bound is the mirror image.
  EXPECT_DOUBLE_EQ(braking_lower_bound(0, -qd, -100, qd_max, c, kDt), -a);
}

TEST(BrakingBound, NearThePositionLimitItBrakesBeforeTheVelocityLimit) {
  const BrakingCapacity c{1000, 10};
  // At rest 1 cm short: the stop allows far less than the velocity part alone would.
  const double far = braking_upper_bound(0, 0, 100, 2.0, c, kDt), near = braking_upper_bound(0, 0, 0.01, 2.0, c, kDt);
  EXPECT_LT(near, 0.5 * far);
  EXPECT_GT(near, 0);
  // Moving at 1 rad/s 1 cm short (stopping at 10 rad/s^2 takes 5 cm): it must brake.
  EXPECT_LT(braking_upper_bound(0, 1.0, 0.01, 2.0, c, kDt), -c.decel);
  // Past the limit with no speed: nothing is safe, the bound says so.
  EXPECT_EQ(braking_upper_bound(0.02, 0.5, 0.01, 2.0, c, kDt), -kBrakingSearch);
}

}  // namespace
}  // namespace davil
