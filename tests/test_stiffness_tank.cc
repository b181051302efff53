// The stiffness tank (controller/stiffness_tank.h): lowering K is free, a raise costs the spring
// energy it adds and is cut short when the tank cannot pay, and a K stream built to pump energy
// into a mass-spring system gets no more than the tank's budget - while without the tank the same
// stream multiplies the system's energy.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/stiffness_tank.h"
#include "env/episode_runner.h"
#include "env/workspace.h"

namespace davil {
namespace {

Vector6d axes(double k) { return Vector6d::Constant(k); }

TEST(StiffnessTank, TheFirstKIsFreeALoweringReturnsItsSpringEnergyARaisePaysIt) {
  StiffnessTank tank;  // 2 J
  const Vector6d e = (Vector6d() << 0.01, 0, 0, 0, 0, 0).finished();
  EXPECT_EQ(tank.admit(axes(1000), e), axes(1000));  // first K: set, not changed
  EXPECT_DOUBLE_EQ(tank.energy(), 2.0);
  // Lowering: at once; 1000 -> 100 on x at 1 cm takes 1/2 * 900 * 1e-4 = 0.045 J out of the spring.
  EXPECT_EQ(tank.admit(axes(100), e), axes(100));
  EXPECT_NEAR(tank.energy(), 2.045, 1e-12);
  // 100 -> 10100 on x at 1 cm: 1/2 * 10000 * 1e-4 = 0.5 J (the other axes have no error).
  EXPECT_EQ(tank.admit(axes(10100), e), axes(10100));
  EXPECT_NEAR(tank.energy(), 1.545, 1e-12);
  EXPECT_NEAR(tank.injected(), 0.5 - 0.045, 1e-12);
  EXPECT_EQ(tank.held_ticks(), 0);
  // Lowering into a full tank: the spring energy beyond the cap is not kept.
  StiffnessTankConfig small;
  small.initial_j = small.max_j = 0.01;
  StiffnessTank full(small);
  full.admit(axes(100000), e);
  full.admit(axes(100), e);
  EXPECT_DOUBLE_EQ(full.energy(), 0.01);
}

TEST(StiffnessTank, ARaiseTheTankCannotPayGoesTheFractionItCanAndAnEmptyTankHoldsK) {
  StiffnessTankConfig cfg;
  cfg.initial_j = 1.0;
  StiffnessTank tank(cfg);
  Vector6d e = Vector6d::Zero();
  e[2] = 0.02;
  e[3] = 0.1;
  tank.admit(axes(100), e);
  // Asked: z 100 -> 100100 (20 J at 2 cm), roll 100 -> 200 (0.5 J), x lowered to 50: the tank has 1 J.
  Vector6d asked = axes(100);
  asked[2] = 100100;
  asked[3] = 200;
  asked[0] = 50;
  const Vector6d k = tank.admit(asked, e);
  const double share = 1.0 / 20.5;
  EXPECT_NEAR(k[2], 100 + share * 100000, 1e-6);
  EXPECT_NEAR(k[3], 100 + share * 100, 1e-9);
  EXPECT_EQ(k[0], 50);   // lowered in full
  EXPECT_EQ(k[1], 100);  // unchanged
  EXPECT_NEAR(tank.energy(), 0.0, 1e-12);
  EXPECT_EQ(tank.held_ticks(), 1);
  // Empty: the raise waits; the dampers refill the tank (share 0.5 of ed' D ed dt).
  EXPECT_EQ(tank.admit(asked, e), k);
  Matrix6d D = Matrix6d::Identity() * 100;
  tank.fill(axes(0.1), D, 0.001);  // dissipates 6 * 100 * 0.01 * 0.001 = 0.006 J
  EXPECT_NEAR(tank.energy(), 0.003, 1e-12);
  // A full tank stops at max_j.
  for (int i = 0; i < 10000; ++i) tank.fill(axes(1.0), D, 0.001);
  EXPECT_DOUBLE_EQ(tank.energy(), cfg.max_j);
}

// A 5 kg mass on a spring, lightly damped. The stream raises K to 100000 N/m at each turning point
// (where |x| is largest: a raise there stores 1/2 dK x^2) and drops it to 100 N/m on the way out
// (free): the classic parametric pump.
double pumped_energy(bool with_tank, double* injected, double* dissipated) {
  StiffnessTankConfig cfg;
  cfg.enabled = with_tank;
  StiffnessTank tank(cfg);
  const double m = 5.0, dt = 0.0005, c = 5.0;  // N s/m: light damping
  double x = 0.01, v = 0;
  *dissipated = 0;
  tank.admit(axes(100), Vector6d::Zero());
  double k = 100;
  for (int i = 0; i < 40000; ++i) {  // 20 s
    const double asked = x * v < 0 ? 100000 : 100;  // stiff on the way in, soft on the way out
    Vector6d e = Vector6d::Zero();
    e[0] = x;
    k = tank.admit(axes(asked), e)[0];
    v += dt * (-k * x - c * v) / m;  // semi-implicit Euler: no energy from the integrator
    x += dt * v;
    Vector6d ed = Vector6d::Zero();
    ed[0] = v;
    tank.fill(ed, Matrix6d::Identity() * c, dt);
    *dissipated += c * v * v * dt;
  }
  *injected = tank.injected();
  return 0.5 * m * v * v + 0.5 * k * x * x;
}

TEST(StiffnessTank, AStreamBuiltToPumpEnergyGetsNoMoreThanTheBudget) {
  const double start = 0.5 * 100 * 0.01 * 0.01;  // 5 mJ
  double injected, dissipated;
  const double without = pumped_energy(false, &injected, &dissipated);
  const double with = pumped_energy(true, &injected, &dissipated);
  std::printf("start %.4f J; pumped without the tank %.3g J, with it %.4f J (paid %.4f J, dissipated %.4f J)\n", start,
              without, with, injected, dissipated);
  EXPECT_GT(without, 100 * start);  // the stream does pump
  // With the tank, the net energy K changes put in is the budget at most: 2 J plus half of what
  // the damper took out, and the system ends with no more than it started with plus that.
  const StiffnessTankConfig cfg;
  EXPECT_LE(injected, cfg.initial_j + cfg.fill_share * dissipated + 1e-9);
  EXPECT_LE(with, start + injected + 1e-6);
  EXPECT_LT(with, start + cfg.initial_j + 1e-6);
}

// In closed loop, a hostile stream: K jumps between the ends of the bins (100 and 100000 N/m, 20
// and 10000 Nm/rad) every tick of a 5 kg carry. Without the tank it squeezes the crate past the
// 100 N bound with thousands of infeasible ticks; with it, the net energy K puts in stays within
// the budget and the squeeze within its 100 N bound. (The crate is lost either way: K chattering
// between the ends of the bins every tick is no way to carry it, passive or not.)
class Hostile : public StiffnessSource {
 public:
  void reset(uint64_t) override {}
  StiffnessPair at(int64_t tick) override {
    const bool stiff = tick % 2 == 0;
    Vector6d k;
    k << Eigen::Vector3d::Constant(stiff ? 100000.0 : 100.0), Eigen::Vector3d::Constant(stiff ? 10000.0 : 20.0);
    return {k, k};
  }
};

// Infeasible ticks: the episode is chaotic either way (joints ride their speed limits from the
// approach on), so their count is compared, not bounded: measured 5963 without the tank and 0
// with it (5663 and 3185 before the braking rows' lead and floor; which ticks go infeasible in a
// lost carry moves with any change of the reference).
TEST(StiffnessTank, AHostileStreamInClosedLoopGetsOnlyTheBudget) {
  EpisodeRunner runner;
  int64_t infeasible_without = 0;
  for (bool tank : {false, true}) {
    Hostile hostile;
    EpisodeConfig c;
    c.task = make_task("crate", 5.0, 40002);
    c.controller.tank.enabled = tank;
    const EpisodeResult r = runner.run(c, hostile);
    std::printf("tank %s: tracking %.4f m, %s, squeeze %.1f N, infeasible %lld, held %lld ticks, net %.3f J\n",
                tank ? "on" : "off", r.metrics.tracking_error(), r.metrics.dropped() ? "dropped" : "held",
                r.metrics.max_internal_force(), (long long)r.metrics.infeasible_ticks(), (long long)r.stiffness_held_ticks,
                r.stiffness_net_j);
    if (tank) {
      EXPECT_LE(r.stiffness_net_j, r.stiffness_budget_j + 1e-9);
      EXPECT_GT(r.stiffness_held_ticks, 1000);  // the stream does ask for what it cannot pay
      EXPECT_LT(r.metrics.max_internal_force(), 100.0);
      EXPECT_LT(r.metrics.infeasible_ticks(), 0.75 * double(infeasible_without));
    } else {
      EXPECT_GT(r.metrics.max_internal_force(), 120.0);  // past the 100 N bound: 176 N measured
      EXPECT_GT(r.metrics.infeasible_ticks(), 1000);
      infeasible_without = r.metrics.infeasible_ticks();
    }
  }
}

}  // namespace
}  // namespace davil
