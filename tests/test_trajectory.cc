// Trajectory: quintic boundary conditions, SLERP, and the pick-and-place plan's continuity,
// derivatives and determinism.
#include <gtest/gtest.h>

#include "trajectory/plan.h"
#include "trajectory/quintic.h"

namespace davil {
namespace {

TEST(Quintic, BoundaryConditionsAndDerivatives) {
  const double T = 2.5;
  Scaling a = quintic(0, T), b = quintic(T, T);
  EXPECT_DOUBLE_EQ(a.s, 0);
  EXPECT_DOUBLE_EQ(a.ds, 0);
  EXPECT_DOUBLE_EQ(a.dds, 0);
  EXPECT_DOUBLE_EQ(b.s, 1);
  EXPECT_DOUBLE_EQ(b.ds, 0);
  EXPECT_DOUBLE_EQ(b.dds, 0);
  EXPECT_NEAR(quintic(1e-9, T).ds, 0, 1e-12);
  EXPECT_NEAR(quintic(T - 1e-9, T).dds, 0, 1e-6);
  EXPECT_DOUBLE_EQ(quintic(T / 2, T).s, 0.5);
  const double h = 1e-6;
  for (double t = 0.1; t < T; t += 0.3) {
    EXPECT_NEAR((quintic(t + h, T).s - quintic(t - h, T).s) / (2 * h), quintic(t, T).ds, 1e-7);
    EXPECT_NEAR((quintic(t + h, T).ds - quintic(t - h, T).ds) / (2 * h), quintic(t, T).dds, 1e-6);
  }
  // Monotone: never overshoots its end points.
  for (double t = 0; t <= T; t += 0.01) {
    EXPECT_GE(quintic(t, T).s, 0);
    EXPECT_LE(quintic(t, T).s, 1 + 1e-12);
  }
}

Pose pose(double x, double y, double z, double yaw, double pitch = 0) {
  Pose p;
  p.p << x, y, z;
  p.q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  return p;
}

TEST(Slerp, EndpointsUnitNormAndAngularVelocity) {
  Pose a = pose(0, 0, 0, 0.2, 0.4), b = pose(1, 2, 3, -1.0, 1.2);
  Motion m0 = interpolate(a, b, 0, 0, 0), m1 = interpolate(a, b, 1, 0, 0);
  EXPECT_LT(m0.pose.q.angularDistance(a.q), 1e-12);
  EXPECT_LT(m1.pose.q.angularDistance(b.q), 1e-9);
  EXPECT_LT((m1.pose.p - b.p).norm(), 1e-12);
  const double h = 1e-6;
  for (double s = 0.05; s < 1; s += 0.1) {
    Motion m = interpolate(a, b, s, 1.0, 0.0);
    EXPECT_NEAR(m.pose.q.norm(), 1.0, 1e-12);
    // Angular velocity (ds = 1) matches the finite difference of the orientation.
    Eigen::Vector3d w = rotation_error(interpolate(a, b, s + h, 0, 0).pose.q, interpolate(a, b, s - h, 0, 0).pose.q) / (2 * h);
    EXPECT_LT((w - m.twist.tail<3>()).norm(), 1e-6);
  }
  // Shortest arc: q and -q describe the same goal.
  Pose bn = b;
  bn.q.coeffs() = -b.q.coeffs();
  EXPECT_LT(interpolate(a, bn, 0.5, 0, 0).pose.q.angularDistance(interpolate(a, b, 0.5, 0, 0).pose.q), 1e-9);
}

class PlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    grasps = GraspTable::load(GraspTable::default_path());
    task.object = "stockpot";
    task.start = pose(0.5, 0, 0, 0);
    task.goal = pose(0.45, 0.1, 0, 0.2);
    task.seed = 42;
    start_tool = {pose(0.3, 0.45, 0.49, 0.3, M_PI), pose(0.3, -0.45, 0.49, -0.3, M_PI)};
  }
  GraspTable grasps;
  Task task;
  std::array<Pose, 2> start_tool;
};

TEST_F(PlanTest, StagesInOrderAndEndsWhereTheTaskSays) {
  Plan plan = make_plan(task, grasps, start_tool);
  PlanSample s;
  plan.sample(0, &s);
  EXPECT_EQ(s.stage, kGrasp);
  for (int a = 0; a < 2; ++a) EXPECT_LT((s.ee[a].pose.p - start_tool[a].p).norm(), 1e-12);
  plan.sample(plan.duration() + 1, &s);
  EXPECT_TRUE(s.done);
  EXPECT_LT((s.object.pose.p - task.goal.p).norm(), 1e-12);
  EXPECT_LT(s.object.pose.q.angularDistance(task.goal.q), 1e-9);
  // Waypoint (the pick's end, after its lift): x, y midway, z raised within the stated range.
  const PlanPhase& pick = plan.phases[4];
  ASSERT_EQ(pick.stage, kPick);
  ASSERT_EQ(pick.phase, kToWaypoint);
  EXPECT_NEAR(pick.end.p.x(), 0.475, 1e-12);
  EXPECT_NEAR(pick.end.p.y(), 0.05, 1e-12);
  EXPECT_GE(pick.end.p.z(), 0.10);
  EXPECT_LE(pick.end.p.z(), 0.30);
  // While held, each hand is the object reference times its grasp.
  plan.sample(pick.t_start + 1.3, &s);
  EXPECT_TRUE(s.grasped);
  Pose expect = s.object.pose * plan.grasp.left;
  EXPECT_LT((s.ee[0].pose.p - expect.p).norm(), 1e-12);
}

TEST_F(PlanTest, ContinuousAcrossEveryPhaseBoundary) {
  Plan plan = make_plan(task, grasps, start_tool);
  for (size_t i = 0; i + 1 < plan.phases.size(); ++i) {
    double t = plan.phases[i].t_end;
    PlanSample before, after;
    plan.sample(t - 1e-9, &before);
    plan.sample(t + 1e-9, &after);
    EXPECT_LT((before.object.pose.p - after.object.pose.p).norm(), 1e-6) << "boundary " << i;
    for (int a = 0; a < 2; ++a) {
      EXPECT_LT((before.ee[a].pose.p - after.ee[a].pose.p).norm(), 1e-6) << "boundary " << i << " arm " << a;
      EXPECT_LT(before.ee[a].pose.q.angularDistance(after.ee[a].pose.q), 1e-6) << "boundary " << i;
      EXPECT_LT((before.ee[a].twist - after.ee[a].twist).norm(), 1e-6) << "boundary " << i;
    }
  }
}

TEST_F(PlanTest, TwistAndAccelerationAreTheDerivativesOfThePose) {
  Plan plan = make_plan(task, grasps, start_tool);
  const double h = 1e-5;
  for (double t = 0.05; t < plan.duration(); t += 0.37) {
    PlanSample m, p, s;
    plan.sample(t - h, &m);
    plan.sample(t + h, &p);
    plan.sample(t, &s);
    for (int a = 0; a < 2; ++a) {
      Eigen::Vector3d v = (p.ee[a].pose.p - m.ee[a].pose.p) / (2 * h);
      Eigen::Vector3d w = rotation_error(p.ee[a].pose.q, m.ee[a].pose.q) / (2 * h);
      EXPECT_LT((v - s.ee[a].twist.head<3>()).norm(), 1e-5) << "t " << t;
      EXPECT_LT((w - s.ee[a].twist.tail<3>()).norm(), 1e-5) << "t " << t;
      Eigen::Matrix<double, 6, 1> acc = (p.ee[a].twist - m.ee[a].twist) / (2 * h);
      EXPECT_LT((acc - s.ee[a].accel).norm(), 1e-4) << "t " << t;
    }
  }
}

TEST_F(PlanTest, ThePickLiftsTheObjectStraightUpBeforeItMovesOn) {
  const PlanTiming timing;
  Plan plan = make_plan(task, grasps, start_tool, timing);
  ASSERT_EQ(plan.phases.size(), 7u);
  const PlanPhase &lift = plan.phases[3], &on = plan.phases[4];
  EXPECT_EQ(lift.stage, kPick);
  EXPECT_EQ(lift.phase, kLift);
  EXPECT_NEAR(lift.t_end - lift.t_start, timing.lift_time, 1e-12);
  EXPECT_NEAR(on.t_end - lift.t_start, timing.pick, 1e-12);  // the pick's length is the paper's
  PlanSample s;
  for (double f : {0.1, 0.5, 0.9, 1.0}) {
    plan.sample(lift.t_start + f * timing.lift_time, &s);
    EXPECT_LT((s.object.pose.p.head<2>() - task.start.p.head<2>()).norm(), 1e-12) << f;  // straight up
    EXPECT_LT(s.object.pose.q.angularDistance(task.start.q), 1e-12) << f;
    EXPECT_GT(s.object.pose.p.z(), task.start.p.z()) << f;
  }
  EXPECT_NEAR(s.object.pose.p.z(), task.start.p.z() + timing.lift, 1e-12);
  plan.sample(on.t_start + 0.5 * (on.t_end - on.t_start), &s);
  EXPECT_GT((s.object.pose.p.head<2>() - task.start.p.head<2>()).norm(), 0.01);  // then on
  // No lift: the paper's single pick phase, start to waypoint.
  PlanTiming paper = timing;
  paper.lift = 0;
  Plan one = make_plan(task, grasps, start_tool, paper);
  ASSERT_EQ(one.phases.size(), 6u);
  EXPECT_EQ(one.phases[3].end.p, on.end.p);
  EXPECT_NEAR(one.duration(), plan.duration(), 1e-12);
  PlanTiming bad = timing;
  bad.lift_time = timing.pick;
  EXPECT_THROW(make_plan(task, grasps, start_tool, bad), std::invalid_argument);
  bad = timing;
  bad.lift = -0.01;
  EXPECT_THROW(make_plan(task, grasps, start_tool, bad), std::invalid_argument);
}

TEST_F(PlanTest, DeterministicForASeed) {
  Plan a = make_plan(task, grasps, start_tool), b = make_plan(task, grasps, start_tool);
  EXPECT_EQ(a.phases[4].end.p, b.phases[4].end.p);
  Task other = task;
  other.seed = 43;
  EXPECT_NE(make_plan(other, grasps, start_tool).phases[4].end.p.z(), a.phases[4].end.p.z());
  EXPECT_THROW(make_plan([&] { Task t = task; t.object = "sofa"; return t; }(), grasps, start_tool),
               std::invalid_argument);
}

}  // namespace
}  // namespace davil
