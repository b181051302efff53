// The posture reference for the approach (controller/grasp_posture.h): both hands' grasp posture,
// inside the joint margins, the same solution the workspace's reach check starts from; and in
// closed loop, a stockpot grasp the start posture let drift onto a joint limit (dropped on the
// pick) is placed with it.
#include <gtest/gtest.h>

#include "controller/grasp_posture.h"
#include "env/episode_runner.h"
#include "env/workspace.h"
#include "tests/old_stockpot_grasp.h"

namespace davil {
namespace {

TEST(GraspPosture, HoldsEveryObjectsGraspInsideTheMarginsAsTheWorkspaceFindsIt) {
  EpisodeRunner runner;
  Workspace ws;
  const DualArmModel& model = runner.model();
  for (const auto& object : runner.grasps().objects()) {
    const Task task = make_task(object, 1.0, 1);
    const Plan plan = make_plan(task, runner.grasps(), {}, {});
    Scene& sc = runner.scene(object, 1.0);
    const Vector14d ready = sc.standard_start().q;
    const Vector14d q = grasp_posture(model, plan, ready);
    const Pose object_start = plan.phases.front().start;
    for (int a = 0; a < 2; ++a) {
      ArmDynamics d;
      model.arm(a).compute(q.segment<7>(7 * a), Vector7d::Zero(), 0.04, &d);
      const Pose want = object_start * (a == 0 ? plan.grasp.left : plan.grasp.right);
      EXPECT_LT((want.p - d.tool.translation()).norm(), 5e-4) << object << " arm " << a;
      EXPECT_LT(want.q.angularDistance(Eigen::Quaterniond(d.tool.linear())), 5e-3) << object << " arm " << a;
      const ArmLimits& l = model.arm(a).limits();
      for (int j = 0; j < 7; ++j) {
        EXPECT_GE(q[7 * a + j], l.q_min[j] + kPostureMargin - 1e-12) << object << " joint " << j;
        EXPECT_LE(q[7 * a + j], l.q_max[j] - kPostureMargin + 1e-12) << object << " joint " << j;
      }
    }
    // The workspace checks reach from the same solution (one IK, one seed).
    const Reach r = ws.reachable(object, task.grasp_pair, task.start);
    ASSERT_TRUE(r.ok) << object << ": " << r.why;
    EXPECT_EQ(r.q, q) << object;
  }
}

// The laptop's right hand grasps half a turn about its axis from the left's (tools/gen_models.py,
// TOP_X_R): from the ready posture both wrists then turn alike, opposite ways, where the same
// orientation for both took the right wrist +2.06 rad, to 0.05 rad of its limit and faster than
// its speed limit on the approach (docs/controller.md, "The laptop's right wrist").
TEST(GraspPosture, TheLaptopsWristsTurnAlikeFromTheReadyPosture) {
  EpisodeRunner runner;
  const Task task = make_task("laptop", 1.0, 1);
  const Plan plan = make_plan(task, runner.grasps(), {}, {});
  const Vector14d ready = runner.scene("laptop", 1.0).standard_start().q;
  const Vector14d q = grasp_posture(runner.model(), plan, ready);
  const double left = q[6] - ready[6], right = q[13] - ready[13];
  std::printf("laptop grasp posture: left wrist turns %+.3f rad, right %+.3f rad\n", left, right);
  EXPECT_NEAR(left, -right, 0.2);
  EXPECT_LT(std::abs(right), 1.5);
  const ArmLimits& l = runner.model().arm(1).limits();
  EXPECT_GT(l.q_max[6] - q[13], 0.5);
  EXPECT_GT(q[13] - l.q_min[6], 0.5);
}

// Measured (docs/controller.md): from the start posture the stockpot's grasp ends 0.007 rad from a
// joint limit and the pick drops it (4583 infeasible ticks, 378 N); from the grasp posture it is
// placed. On the paper's one-phase pick (lift 0): the pick's lift-off (plan.h) also keeps this
// pot, so with it the start posture's grasp is no longer tested. With the right-hand grasp the
// stockpot had before its half turn: today's keeps the wrist far from its limit.
TEST(GraspPosture, InClosedLoopAStockpotTheStartPostureDropsIsPlaced) {
  const OldStockpotGraspModels old;
  EpisodeRunner runner(old.dir());
  Vector6d K;
  K << 12800, 12800, 12800, 1280, 1280, 1280;
  FixedStiffness stiff(K);
  EpisodeConfig c;
  Workspace ws(old.dir());  // the goal as that grasp draws it
  c.task = make_task(ws, load_workspace(old.dir() + "/workspace.txt").at("stockpot"), "stockpot", 5.0, 20002);
  c.timing.lift = 0;
  c.controller.posture = PostureReference::kStart;
  const EpisodeMetrics from_start = runner.run(c, stiff).metrics;
  c.controller.posture = PostureReference::kGrasp;
  const EpisodeMetrics from_grasp = runner.run(c, stiff).metrics;
  std::printf("start posture: tracking %.4f m, %s, infeasible %lld; grasp posture: %.4f m, %s, infeasible %lld\n",
              from_start.tracking_error(), from_start.dropped() ? "dropped" : "placed",
              (long long)from_start.infeasible_ticks(), from_grasp.tracking_error(),
              from_grasp.dropped() ? "dropped" : "placed", (long long)from_grasp.infeasible_ticks());
  EXPECT_TRUE(from_start.dropped());
  EXPECT_TRUE(from_grasp.success());
  EXPECT_LT(from_grasp.tracking_error(), 0.05);
}

}  // namespace
}  // namespace davil
