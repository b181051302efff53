// CommandGuard: what reaches the physics from a received command.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim_server/command_guard.h"

namespace davil {
namespace {

GuardLimits limits() {
  GuardLimits l;
  for (int i = 0; i < kDof; ++i) {
    l.tau_max[i] = i % 7 < 4 ? 87 : 12;
    l.hold_damping[i] = 10;
    l.hold_stiffness[i] = 100;
  }
  return l;
}

TorqueCommand cmd(const Vector14d& tau, int64_t tick) {
  TorqueCommand c;
  c.state_tick = tick;
  c.num_joints = kDof;
  c.tau = tau.data();
  c.finger_width = {0.02, 0.03};
  c.finger_force = {70, 40};
  return c;
}

TEST(CommandGuard, AcceptedCommandIsAppliedAsGiven) {
  CommandGuard g(limits());
  Vector14d tau = Vector14d::LinSpaced(-5, 5);
  ASSERT_EQ(g.submit(cmd(tau, 0), 0), Verdict::kAccepted);
  SimInput in = g.input(0, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  EXPECT_FALSE(g.fallback());
  EXPECT_EQ(in.tau, tau);
  EXPECT_EQ(in.finger_width[1], 0.03);
  EXPECT_EQ(in.finger_force[1], 40);
}

TEST(CommandGuard, BadCommandsAreRejectedCountedAndNeverApplied) {
  CommandGuard g(limits());
  Vector14d good = Vector14d::Constant(1.0);
  ASSERT_EQ(g.submit(cmd(good, 0), 0), Verdict::kAccepted);
  Vector14d nan = good;
  nan[9] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(g.submit(cmd(nan, 1), 1), Verdict::kNotFinite);
  Vector14d inf = good;
  inf[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(g.submit(cmd(inf, 1), 1), Verdict::kNotFinite);
  TorqueCommand short_cmd = cmd(good, 1);
  short_cmd.num_joints = 7;
  EXPECT_EQ(g.submit(short_cmd, 1), Verdict::kWrongSize);
  TorqueCommand wide = cmd(good, 1);
  wide.finger_width[0] = 0.2;
  EXPECT_EQ(g.submit(wide, 1), Verdict::kOutOfRange);
  TorqueCommand strong = cmd(good, 1);
  strong.finger_force[1] = -1;
  EXPECT_EQ(g.submit(strong, 1), Verdict::kOutOfRange);
  EXPECT_EQ(g.submit(cmd(good * 2, 5), 1), Verdict::kFromFuture);
  EXPECT_EQ(g.rejected(), 6);
  SimInput in = g.input(1, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  EXPECT_EQ(in.tau, good);  // still the last good command
  EXPECT_TRUE(in.tau.allFinite());
}

TEST(CommandGuard, TorqueClampedToLimitsAndRate) {
  CommandGuard g(limits());
  ASSERT_EQ(g.submit(cmd(Vector14d::Zero(), 0), 0), Verdict::kAccepted);
  g.input(0, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  ASSERT_EQ(g.submit(cmd(Vector14d::Constant(500.0), 1), 1), Verdict::kAccepted);
  SimInput in = g.input(1, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  // 1000 Nm/s at 1 ms: one newton-metre per tick.
  for (int i = 0; i < kDof; ++i) EXPECT_DOUBLE_EQ(in.tau[i], 1.0);
  for (int t = 2; t < 200; ++t) {
    ASSERT_EQ(g.submit(cmd(Vector14d::Constant(500.0), t), t), Verdict::kAccepted);
    in = g.input(t, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  }
  for (int i = 0; i < kDof; ++i) EXPECT_DOUBLE_EQ(in.tau[i], i % 7 < 4 ? 87 : 12);
  EXPECT_GT(g.clamped(), 0);
}

// The fallback holds the posture the arm had when the commands stopped (gravity compensation +
// joint PD about it), latched once per fallback, and fresh commands take over through the rate
// limit (no torque jump leaving the hold).
TEST(CommandGuard, FallbackHoldsThePostureWhereTheCommandsStopped) {
  GuardLimits l = limits();
  l.tau_rate_max = 5000;  // 5 Nm a tick: the PD steps below pass unclamped
  CommandGuard g(l);
  Vector14d bias = Vector14d::Constant(1.0), q0 = Vector14d::Constant(0.3), zero = Vector14d::Zero();
  Vector14d tau = Vector14d::Constant(1.0);
  ASSERT_EQ(g.submit(cmd(tau, 0), 0), Verdict::kAccepted);
  SimInput in = g.input(0, bias, q0, zero);
  EXPECT_FALSE(g.fallback());
  in = g.input(21, bias, q0, zero);  // stale: hold q0
  ASSERT_TRUE(g.fallback());
  EXPECT_EQ(g.held_posture(), q0);
  EXPECT_TRUE(in.tau.isApprox(bias));
  // The arm sags 0.01 rad and moves at 0.05 rad/s: the PD pushes back about q0, not about
  // wherever the arm is now.
  Vector14d q = q0 - Vector14d::Constant(0.01), qd = Vector14d::Constant(-0.05);
  in = g.input(22, bias, q, qd);
  for (int i = 0; i < kDof; ++i) EXPECT_NEAR(in.tau[i], 1.0 + 100 * 0.01 + 10 * 0.05, 1e-12);
  in = g.input(23, bias, q - Vector14d::Constant(0.01), zero);
  EXPECT_EQ(g.held_posture(), q0);  // latched once
  // Fresh commands again: applied, but no faster than the rate limit from the hold's torque.
  Vector14d far = Vector14d::Constant(-5.0);
  ASSERT_EQ(g.submit(cmd(far, 24), 24), Verdict::kAccepted);
  SimInput back = g.input(24, bias, q, zero);
  EXPECT_FALSE(g.fallback());
  for (int i = 0; i < kDof; ++i) EXPECT_NEAR(back.tau[i], in.tau[i] - 5.0, 1e-12);  // 5000 Nm/s x 1 ms
  // A later fallback latches the posture of its own start.
  Vector14d q2 = Vector14d::Constant(-0.2);
  g.input(60, bias, q2, zero);
  ASSERT_TRUE(g.fallback());
  EXPECT_EQ(g.held_posture(), q2);
}

TEST(CommandGuard, StaleCommandFallsBackToTheHold) {
  CommandGuard g(limits());
  Vector14d bias = Vector14d::Constant(3.0), qd = Vector14d::Constant(0.1);
  // No command yet: fallback from the first tick.
  SimInput in = g.input(0, bias, Vector14d::Zero(), qd);
  EXPECT_TRUE(g.fallback());
  EXPECT_TRUE(in.tau.isApprox(Vector14d::Constant(2.0)));
  Vector14d tau = Vector14d::Constant(2.5);
  ASSERT_EQ(g.submit(cmd(tau, 10), 10), Verdict::kAccepted);
  in = g.input(10, bias, Vector14d::Zero(), qd);
  EXPECT_FALSE(g.fallback());
  in = g.input(30, bias, Vector14d::Zero(), qd);  // 20 ticks old: still valid
  EXPECT_FALSE(g.fallback());
  in = g.input(31, bias, Vector14d::Zero(), qd);  // 21 ticks old: stale
  EXPECT_TRUE(g.fallback());
  // Held at the same posture: C qd + g, plus the load the last command carried (2.5 - 3), minus
  // the damping.
  EXPECT_TRUE(in.tau.isApprox(Vector14d::Constant(3.0 - 0.5 - 1.0)));
}

TEST(CommandGuard, OlderCommandDoesNotReplaceNewer) {
  CommandGuard g(limits());
  ASSERT_EQ(g.submit(cmd(Vector14d::Constant(1.0), 8), 8), Verdict::kAccepted);
  ASSERT_EQ(g.submit(cmd(Vector14d::Constant(-1.0), 7), 8), Verdict::kAccepted);
  EXPECT_EQ(g.input(8, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero()).tau, Vector14d::Constant(1.0));
}

TEST(CommandGuard, NegativeClampAndDownwardRateLimit) {
  CommandGuard g(limits());
  ASSERT_EQ(g.submit(cmd(Vector14d::Constant(10.0), 0), 0), Verdict::kAccepted);
  g.input(0, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  // A jump down is limited to 1 Nm per tick as much as a jump up.
  ASSERT_EQ(g.submit(cmd(Vector14d::Constant(-500.0), 1), 1), Verdict::kAccepted);
  SimInput in = g.input(1, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  for (int i = 0; i < kDof; ++i) EXPECT_DOUBLE_EQ(in.tau[i], 9.0);
  for (int t = 2; t < 200; ++t) {
    g.submit(cmd(Vector14d::Constant(-500.0), t), t);
    in = g.input(t, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  }
  for (int i = 0; i < kDof; ++i) EXPECT_DOUBLE_EQ(in.tau[i], i % 7 < 4 ? -87 : -12);  // negative limit
}

TEST(CommandGuard, ResetForgetsTheCommandAndTheTorqueHistory) {
  CommandGuard g(limits());
  g.submit(cmd(Vector14d::Constant(5.0), 0), 0);
  g.input(0, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  g.reset();
  SimInput in = g.input(0, Vector14d::Constant(50.0), Vector14d::Zero(), Vector14d::Zero());
  EXPECT_TRUE(g.fallback());  // the old command is gone
  // No rate limit from before the reset: the fallback's 50 Nm applies at once.
  for (int i = 0; i < kDof; ++i) EXPECT_DOUBLE_EQ(in.tau[i], std::min(50.0, i % 7 < 4 ? 87.0 : 12.0));
  EXPECT_EQ(in.finger_width[0], kMaxFingerWidth);  // hands back to open
  // The new episode's first command is accepted and applied.
  ASSERT_EQ(g.submit(cmd(Vector14d::Constant(1.0), 0), 0), Verdict::kAccepted);
  g.input(0, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  EXPECT_FALSE(g.fallback());
}

TEST(CommandGuard, FingerFieldsNanOrOutOfRangeAreRejected) {
  CommandGuard g(limits());
  Vector14d good = Vector14d::Constant(1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    double width0, force1;
    Verdict want;
  } cases[] = {{nan, 40, Verdict::kNotFinite},   {0.02, nan, Verdict::kNotFinite}, {-0.001, 40, Verdict::kOutOfRange},
               {0.0801, 40, Verdict::kOutOfRange}, {0.02, 70.01, Verdict::kOutOfRange}, {0.0, 0.0, Verdict::kAccepted},
               {0.08, 70.0, Verdict::kAccepted}};
  for (const Case& c : cases) {
    TorqueCommand t = cmd(good, 0);
    t.finger_width[0] = c.width0;
    t.finger_force[1] = c.force1;
    EXPECT_EQ(g.submit(t, 0), c.want) << c.width0 << " " << c.force1;
  }
  EXPECT_EQ(g.rejected(), 5);
  SimInput in = g.input(0, Vector14d::Zero(), Vector14d::Zero(), Vector14d::Zero());
  EXPECT_TRUE(std::isfinite(in.finger_width[0]) && in.finger_width[0] >= 0 && in.finger_width[0] <= kMaxFingerWidth);
}

}  // namespace
}  // namespace davil
