// The load feed-forward (TaskControllerConfig::load_feedforward): the held object's weight, half at
// each hand, in every law's gravity model. Its torque is exactly J_z' w / 2 per arm on top of the
// same accelerations (QP) or the same law (the IC baselines); it is taken up over the pick's lift;
// and in closed loop a 5 kg object at the softest K of the bins is carried where, without it, it
// sags past the drop rule.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "controller/dual_active_set_solver.h"
#include "controller/ic_controller.h"
#include "controller/osc_ic_controller.h"
#include "controller/qp_controller.h"
#include "controller/task_controller.h"
#include "env/episode_runner.h"
#include "env/workspace.h"

namespace davil {
namespace {

// The first tick the QP sees a load: the same accelerations (the impedance and posture tasks do
// not read the bias) with each arm's torque raised by J_z' w / 2, the torque that holds w / 2 up.
TEST(LoadFeedforward, TheTorqueHoldsHalfTheWeightUpAtEachHand) {
  EpisodeRunner runner;
  EpisodeConfig c;
  c.task = make_task("crate", 5.0, 101);
  std::array<ControlOutput, 2> out;
  std::array<ControlInput, 2> seen;
  for (int i = 0; i < 2; ++i) {
    EpisodeConfig ci = c;
    ci.controller.load_feedforward = i == 1;
    int64_t tick = 0;
    // One carried tick, well inside the tasks' rows: the pick's end.
    const Plan plan = make_plan(c.task, runner.grasps(), {}, c.timing);
    double pick_end = 0;
    for (const PlanPhase& p : plan.phases)
      if (p.stage == kPick) pick_end = p.t_end;
    const int64_t at = int64_t(pick_end / 0.001) - 100;
    ci.input_hook = [&](ControlInput& in) {
      if (tick == at) seen[i] = in;
    };
    ci.on_command = [&](int64_t t, const PlanSample&, ControlOutput& cmd) {
      if (t == at) out[i] = cmd;
      tick = t + 1;
    };
    ci.stop_when_dropped = true;
    FixedStiffness K(parse_stiffness("12800,12800,12800,1280,1280,1280"));
    runner.run(ci, K);
  }
  EXPECT_EQ(seen[0].load_weight, 0.0);
  EXPECT_NEAR(seen[1].load_weight, 5.0 * 9.81, 1e-9);  // taken up fully by the pick's end
  // Two different episodes by then, so compare each with its own model: the law's torque against
  // M qdd + h + J_z' w / 2 for the state it saw.
  DualArmModel model;
  for (int i = 0; i < 2; ++i) {
    std::array<ArmDynamics, 2> d;
    model.compute(seen[i].q, seen[i].qd, seen[i].finger_width, &d);
    // Fresh laws on that one input, without last tick's torque: its rate rows would tie the
    // torque to the episode's own, with its own load in it.
    ControlInput in = seen[i];
    in.has_tau_prev = false;
    ControlOutput o, o0;
    QpController qp(model, std::make_unique<DualActiveSetSolver>(), QpControllerConfig{});
    qp.compute(in, &o);
    in.load_weight = 0;
    QpController qp0(model, std::make_unique<DualActiveSetSolver>(), QpControllerConfig{});
    qp0.compute(in, &o0);
    ASSERT_EQ(o.qp_status, 0);
    ASSERT_EQ(o0.qp_status, 0);
    for (int a = 0; a < 2; ++a) {
      const Vector7d extra = 0.5 * seen[i].load_weight * d[a].J.row(2).transpose();
      EXPECT_LT((o.tau.segment<7>(7 * a) - o0.tau.segment<7>(7 * a) - extra).norm(), 1e-6) << "episode " << i << " arm " << a;
    }
  }
}

// The IC baselines get the same payload: their torque, on any one input, is J_z' w / 2 per arm more.
TEST(LoadFeedforward, TheImpedanceBaselinesHoldHalfTheWeightUpAtEachHandToo) {
  DualArmModel model;
  ControlInput in;
  Vector7d ready;
  ready << 0.1, -0.6, 0.05, -2.2, 0.1, 1.7, 0.7;  // away from every limit and singularity
  in.q << ready, ready;
  in.qd.setConstant(0.05);
  in.finger_width = {0.03, 0.03};
  for (int a = 0; a < 2; ++a) {
    in.K[a] << 800, 800, 800, 80, 80, 80;
    in.ref.ee[a].pose.p = Eigen::Vector3d(0.4, a == 0 ? 0.2 : -0.2, 0.3);
  }
  std::array<ArmDynamics, 2> d;
  model.compute(in.q, in.qd, in.finger_width, &d);
  IcController ic(model, IcControllerConfig{});
  OscIcController osc(model, OscIcControllerConfig{});
  for (ControlLaw* law : {static_cast<ControlLaw*>(&ic), static_cast<ControlLaw*>(&osc)}) {
    law->set_posture(in.q);
    ControlOutput with, without;
    in.load_weight = 2.5 * 9.81;
    law->compute(in, &with);
    in.load_weight = 0;
    law->compute(in, &without);
    for (int a = 0; a < 2; ++a) {
      const Vector7d extra = 0.5 * 2.5 * 9.81 * d[a].J.row(2).transpose();
      EXPECT_GT(extra.norm(), 1.0);
      EXPECT_LT((with.tau.segment<7>(7 * a) - without.tau.segment<7>(7 * a) - extra).norm(), 1e-9)
          << law->name() << " arm " << a;
    }
  }
}

// The softest K of the policy's bins, 5 kg, ideal: without the weight fed forward the chair sags
// past the drop rule (mg / 2K = 0.25 m); with it, it is carried.
TEST(LoadFeedforward, InClosedLoopAFiveKgChairAtTheSoftestKIsCarried) {
  EpisodeRunner runner;
  FixedStiffness K(parse_stiffness("100,100,100,10,10,10"));
  double err[2];
  bool dropped[2];
  for (int i = 0; i < 2; ++i) {
    EpisodeConfig c;
    c.task = make_task("chair", 5.0, 101);
    c.controller.load_feedforward = i == 1;
    const EpisodeResult r = runner.run(c, K);
    err[i] = r.metrics.max_object_error();
    dropped[i] = r.metrics.dropped();
  }
  std::printf("chair 5 kg, 100 N/m: largest object error %.3f m without the load fed forward, %.3f m with it\n", err[0],
              err[1]);
  EXPECT_TRUE(dropped[0]);
  EXPECT_FALSE(dropped[1]);
  EXPECT_LT(err[1], 0.5 * err[0]);
}

}  // namespace
}  // namespace davil
