// The bandwidth cap (controller/task_controller.h): K is scaled down until the impedance's fastest
// mode is at most the cap, keeping the ratios between axes; auto gives it to a loop with a tick
// of delay only; and in closed loop, the real condition at 100000 N/m - four times its edge -
// drops a monitor without it and places it with it (docs/controller.md, "The bandwidth cap").
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "controller/task_controller.h"
#include "env/episode_runner.h"
#include "env/workspace.h"

namespace davil {
namespace {

double fastest_mode(const Vector6d& K, const Matrix6d& mobility) {
  const Vector6d sk = K.cwiseSqrt();
  const Matrix6d S = sk.asDiagonal() * mobility * sk.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Matrix6d>(S).eigenvalues()[5];
}

TEST(BandwidthCap, ScalesKUntilTheFastestModeIsTheCapAndKeepsTheAxesRatios) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), k(100, 100000);
  for (int trial = 0; trial < 50; ++trial) {
    Matrix6d A;
    for (int i = 0; i < 36; ++i) A(i / 6, i % 6) = u(rng);
    const Matrix6d mobility = A * A.transpose() + 0.1 * Matrix6d::Identity();  // SPD, like J M^-1 J'
    Vector6d K;
    for (int i = 0; i < 6; ++i) K[i] = k(rng);
    const double w = std::sqrt(fastest_mode(K, mobility));
    // A cap above the fastest mode leaves K as it is, bit for bit.
    EXPECT_EQ(bandwidth_capped(K, mobility, 1.01 * w), K);
    // A cap below it: the fastest mode lands on the cap, every axis scaled alike.
    const Vector6d capped = bandwidth_capped(K, mobility, 0.5 * w);
    EXPECT_NEAR(fastest_mode(capped, mobility), 0.25 * w * w, 1e-9 * w * w);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(capped[i] / K[i], 0.25, 1e-12);
  }
  // A law that reports no mobility (zero) is left alone.
  const Vector6d K = Vector6d::Constant(1e5);
  EXPECT_EQ(bandwidth_capped(K, Matrix6d::Zero(), 10.0), K);
}

TEST(BandwidthCap, ParsesAutoOffOrAPositiveRateAndNamesTheChoicesOtherwise) {
  EXPECT_EQ(parse_bandwidth("auto"), kBandwidthAuto);
  EXPECT_EQ(parse_bandwidth("off"), 0.0);
  EXPECT_EQ(parse_bandwidth("150"), 150.0);
  for (const char* bad : {"", "fast", "-3", "0", "nan", "inf", "150rad"}) {
    try {
      parse_bandwidth(bad);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("auto, off"), std::string::npos) << e.what();
    }
  }
}

// Measured on 36 unseen goals a K (docs/controller.md): without the cap, the real condition drops
// every monitor above 25600 N/m, joints far past their speed limits; with it, none up to 100000.
TEST(BandwidthCap, InClosedLoopTheRealConditionFarPastItsEdgeHoldsTheMonitorOnlyWithTheCap) {
  EpisodeRunner runner;
  Vector6d K;
  K << 100000, 100000, 100000, 10000, 10000, 10000;
  FixedStiffness stiff(K);
  EpisodeConfig c;
  c.task = make_task("monitor", 0.5, 40001);
  c.condition = ArmCondition::by_name("real");
  c.controller.bandwidth_max = 0;
  const EpisodeMetrics off = runner.run(c, stiff).metrics;
  c.controller.bandwidth_max = kBandwidthAuto;  // the runner's loop has the condition's tick of delay
  const EpisodeMetrics capped = runner.run(c, stiff).metrics;
  std::printf("without the cap: %s, %lld infeasible ticks, %.0f N, speed %.2fx its limit; with it: %s, tracking %.4f m, "
              "%lld infeasible, %.1f N, speed %.2fx\n",
              off.dropped() ? "dropped" : "placed", (long long)off.infeasible_ticks(), off.max_internal_force(),
              off.joint_speed_ratio(), capped.dropped() ? "dropped" : "placed", capped.tracking_error(),
              (long long)capped.infeasible_ticks(), capped.max_internal_force(), capped.joint_speed_ratio());
  EXPECT_TRUE(off.dropped());
  EXPECT_GT(off.joint_speed_ratio(), 1.1);  // 1.20 measured (2.50 before the braking rows' lead and floor)
  EXPECT_FALSE(capped.dropped());
  EXPECT_LT(capped.tracking_error(), 0.002);
  EXPECT_EQ(capped.infeasible_ticks(), 0);
  EXPECT_LT(capped.max_internal_force(), 100.0);
  EXPECT_EQ(capped.joint_limit_excess(), 0.0);
  EXPECT_LT(capped.joint_speed_ratio(), 1.05);  // the reported (noisy) speed: 0.99 measured
  // The ideal condition has no delay: auto leaves K alone, the torques those of no cap.
  c.condition = ArmCondition();
  c.record_torques = true;
  const EpisodeResult ideal_auto = runner.run(c, stiff);
  c.controller.bandwidth_max = 0;
  const EpisodeResult ideal_off = runner.run(c, stiff);
  EXPECT_EQ(ideal_auto.torques, ideal_off.torques);
}

}  // namespace
}  // namespace davil
