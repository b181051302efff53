// ControllerCore, the controller tick both wirings share: the first plan of an episode is kept
// (until the episode starts, a later-sent one replaces it; one sent before its episode began is
// dropped);
// a decision replaces the K in force only when it is in range and newer; an episode starts at
// its first state and its plan waits through an outage the driver held; the hold is gravity
// compensation; the mode is a choice among four, named when wrong.
#include <gtest/gtest.h>

#include "robot/limits.h"
#include "controller/controller_core.h"
#include "env/episode_runner.h"
#include "env/workspace.h"
#include "node/rt_clock.h"
#include "sim_server/sim_core.h"

namespace davil {
namespace {

struct Fixture {
  EpisodeRunner runner;
  SimCore sim{{default_models_dir(), "crate", 1.0}, ArmCondition::by_name("ideal")};
  Task task = make_task("crate", 1.0, 3);
  Plan plan() {
    Eigen::Matrix<double, 7, 1> p;
    task.start.to7(p.data());
    sim.start(task.object, task.mass, p, 3);
    return make_plan(task, runner.grasps(), tool_poses(sim.scene().state()), PlanTiming());
  }
  // Runs n ticks of the core against the sim, skipping the states in [skip_from, skip_to).
  void run(ControllerCore& core, int64_t episode, int n, int64_t skip_from = -1, int64_t skip_to = -1) {
    ControlOutput out;
    for (int i = 0; i < n; ++i) {
      const SimState& s = sim.state();
      if (s.tick < skip_from || s.tick >= skip_to) {
        core.tick(episode, view_of(s), {s.time, sim.guard().fallback(), sim.guard().applied(), sim.guard().rejected()}, &out);
        TorqueCommand c;
        c.state_tick = s.tick;
        c.num_joints = kDof;
        c.tau = out.tau.data();
        c.finger_width = out.finger_width;
        c.finger_force = out.finger_force;
        sim.submit(c);
      }
      sim.step();
    }
  }
};

StiffnessDecision decision(double k, int64_t episode, int64_t tick, int64_t utime) {
  StiffnessDecision d;
  d.k = {Vector6d::Constant(k), Vector6d::Constant(k)};
  d.episode = episode;
  d.state_tick = tick;
  d.utime = utime;
  return d;
}

TEST(ControllerCore, TheFirstPlanOfAnEpisodeIsKept) {
  Fixture f;
  ControllerCore core(f.runner.model(), {});
  EXPECT_FALSE(core.ready_for(1));
  Plan p = f.plan();
  EXPECT_TRUE(core.add_plan(1, p));
  EXPECT_TRUE(core.ready_for(1));
  Plan other = p;
  other.phases[0].end.p.x() += 0.3;
  EXPECT_FALSE(core.add_plan(1, other));  // a repeat (or a corrupted copy) does not replace it
  f.run(core, 1, 5);
  EXPECT_EQ(core.task()->plan().phases[0].end.p.x(), p.phases[0].end.p.x());
  EXPECT_FALSE(core.add_plan(0, p));  // an episode before the running one
  EXPECT_FALSE(core.ready_for(0));
}

TEST(ControllerCore, UntilItsEpisodeStartsALaterPlanReplacesACopyOfAnOldOne) {
  // A corrupted copy of episode 1's plan, its episode byte flipped to 2, arrives before episode
  // 2's real plan. The real one (sent later) replaces it; once episode 2 runs, nothing does.
  Fixture f;
  ControllerCore core(f.runner.model(), {});
  const int64_t now = wall_us();
  Plan real = f.plan();
  Plan copy = real;
  copy.phases[0].end.p.x() += 0.3;
  EXPECT_TRUE(core.add_plan(2, copy, now - 9000000));
  EXPECT_FALSE(core.add_plan(2, real, now - 9500000));  // not later: a copy too
  EXPECT_TRUE(core.add_plan(2, real, now));
  f.run(core, 2, 5);
  EXPECT_EQ(core.task()->plan().phases[0].end.p.x(), real.phases[0].end.p.x());
  EXPECT_FALSE(core.add_plan(2, copy, now + 1000));  // the running episode's plan stays
  EXPECT_EQ(core.task()->plan().phases[0].end.p.x(), real.phases[0].end.p.x());
}

TEST(ControllerCore, APlanSentBeforeItsEpisodeBeganIsDropped) {
  Fixture f;
  ControllerCore core(f.runner.model(), {});
  const int64_t now = wall_us();
  EXPECT_TRUE(core.add_plan(3, f.plan(), now - 9000000));  // an old plan's copy, renamed
  EXPECT_TRUE(core.add_plan(4, f.plan(), now - 500000));   // the real one (another host's clock, 0.5 s behind)
  EXPECT_TRUE(core.drop_plan_older_than(3, now));
  EXPECT_FALSE(core.ready_for(3));  // the episode waits for its real plan
  EXPECT_FALSE(core.drop_plan_older_than(4, now));
  EXPECT_TRUE(core.ready_for(4));
  EXPECT_TRUE(core.add_plan(3, f.plan(), now + 100));
  EXPECT_TRUE(core.ready_for(3));
  // The in-process wiring's plans are trusted.
  ControllerCore in_process(f.runner.model(), {});
  EXPECT_TRUE(in_process.add_plan(0, f.plan()));
  EXPECT_FALSE(in_process.drop_plan_older_than(0, now));
  EXPECT_FALSE(in_process.add_plan(0, f.plan()));
}

TEST(ControllerCore, ADecisionReplacesTheKInForceOnlyWhenInRangeAndNewer) {
  Fixture f;
  ControllerCore core(f.runner.model(), {});
  const int64_t now = wall_us();
  EXPECT_EQ(core.stiffness()[0], default_stiffness());
  EXPECT_EQ(core.offer_stiffness(decision(2000, 0, 10, now), nullptr), StiffnessVerdict::kApplied);
  EXPECT_EQ(core.stiffness()[1], Vector6d::Constant(2000));
  EXPECT_TRUE(core.has_decision_for(0, 10));
  EXPECT_FALSE(core.has_decision_for(0, 20));
  StiffnessDecision bad = decision(3000, 0, 20, now + 1);
  bad.k[1][4] = std::nan("");
  EXPECT_EQ(core.offer_stiffness(bad, nullptr), StiffnessVerdict::kOutOfRange);
  bad.k[1][4] = kMaxStiffness * 1.01;
  EXPECT_EQ(core.offer_stiffness(bad, nullptr), StiffnessVerdict::kOutOfRange);
  EXPECT_EQ(core.offer_stiffness(decision(3000, 0, 10, now + 2), nullptr), StiffnessVerdict::kNotNewer);  // same state
  EXPECT_EQ(core.offer_stiffness(decision(3000, 0, 20, now), nullptr), StiffnessVerdict::kNotNewer);      // same sender time
  EXPECT_EQ(core.offer_stiffness(decision(3000, 0, 20, now + 60000000), nullptr), StiffnessVerdict::kNotNewer);  // from the future
  StateKey head;
  head.episode = 0;
  head.tick = 20;
  EXPECT_EQ(core.offer_stiffness(decision(3000, 0, 20 + ControllerCore::kAheadTicks + 1, now + 3), &head), StiffnessVerdict::kAhead);
  EXPECT_EQ(core.offer_stiffness(decision(3000, 2, 0, now + 3), &head), StiffnessVerdict::kAhead);
  EXPECT_EQ(core.stiffness()[0], Vector6d::Constant(2000));  // none of those took effect
  EXPECT_EQ(core.offer_stiffness(decision(3000, 0, 30, now + 4), &head), StiffnessVerdict::kApplied);
  EXPECT_EQ(core.stiffness()[0], Vector6d::Constant(3000));
  // Once episode 1 runs, a decision for episode 0 is late.
  core.add_plan(1, f.plan());
  f.run(core, 1, 1);
  EXPECT_EQ(core.offer_stiffness(decision(4000, 0, 40, now + 5), nullptr), StiffnessVerdict::kLate);
}

// The in-process wiring's K comes through the same door: a source's K out of range stops the
// episode at its first tick, with the arm and axis named.
TEST(ControllerCore, AnInProcessSourcesKOutOfRangeIsRefusedAndNamed) {
  struct Negative : StiffnessSource {
    void reset(uint64_t) override {}
    StiffnessPair at(int64_t) override { return {Vector6d::Constant(1000), Vector6d::Constant(-1)}; }
  } negative;
  EpisodeRunner runner;
  EpisodeConfig c;
  c.task = make_task("crate", 1.0, 3);
  try {
    runner.run(c, negative);
    ADD_FAILURE() << "a negative K was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("arm 1: axis 0 is -1"), std::string::npos) << e.what();
  }
}

TEST(ControllerCore, ThePlanWaitsThroughAnOutageTheDriverHeld) {
  Fixture f;
  ControllerCore a(f.runner.model(), {}), b(f.runner.model(), {});
  a.add_plan(0, f.plan());
  f.run(a, 0, 400);  // no outage: the plan runs with the ticks
  EXPECT_DOUBLE_EQ(a.task()->plan_tick(), 399);
  b.add_plan(0, f.plan());
  f.run(b, 0, 400, 100, 100 + kStaleTicks + 30);  // 50 states missed
  EXPECT_EQ(b.last_tick(), 399);
  EXPECT_LT(b.task()->plan_tick(), 399 - 40);  // resumed from where it stopped, ramping up
  ControllerCore c(f.runner.model(), {});
  c.add_plan(0, f.plan());
  f.run(c, 0, 400, 100, 100 + kStaleTicks);  // within the staleness limit: no hold
  EXPECT_DOUBLE_EQ(c.task()->plan_tick(), 399);
}

TEST(ControllerCore, TheHoldIsGravityCompensationAndReportsItsDrift) {
  Fixture f;
  ControllerCoreConfig hc;
  hc.mode = ControlMode::kHold;
  hc.hold_duration_s = 0.2;
  ControllerCore core(f.runner.model(), hc);
  EXPECT_EQ(core.task(), nullptr);
  EXPECT_TRUE(core.ready_for(5));  // no plan needed
  f.plan();
  ControlOutput out;
  const SimState& s = f.sim.state();
  core.tick(5, view_of(s), {s.time, false, 0, 0}, &out);
  EXPECT_TRUE(out.tau.isApprox(f.runner.model().bias(s.q, s.qd, s.finger_width)));
  f.run(core, 5, 300);
  EXPECT_TRUE(core.finished());
  const ControllerCore::HoldReport r = core.hold_report();
  EXPECT_TRUE(r.held);
  EXPECT_NEAR(r.seconds, 0.299, 1e-9);  // states 0 to 299
  EXPECT_LT(r.drift_rad, 0.01);
  EXPECT_EQ(r.applied, 299);
}

TEST(ControllerCore, ModesAreFourAndNamedWhenWrong) {
  for (ControlMode m : {ControlMode::kQp, ControlMode::kIc, ControlMode::kIcOsc, ControlMode::kHold})
    EXPECT_EQ(parse_control_mode(mode_name(m)), m);
  EXPECT_EQ(status_code(ControlMode::kIcOsc), 3);
  EXPECT_EQ(status_code(ControlMode::kHold), 2);
  try {
    parse_control_mode("osc");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'osc'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("qp, ic, ic-osc, hold"), std::string::npos);
  }
}

}  // namespace
}  // namespace davil
