// The posture reference through the carry (controller/carry_posture.h): knots that hold both hands
// on the plan's path inside the joint margins, a spline whose velocity and acceleration are its
// own derivatives, a reference that starts at the contact posture and ends on the path; and in
// closed loop, the monitor a held contact posture let drift tracks several times better with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "controller/carry_posture.h"
#include "controller/grasp_posture.h"
#include "env/episode_runner.h"
#include "env/workspace.h"

namespace davil {
namespace {

struct Fixture {
  EpisodeRunner runner;
  Plan plan;
  Vector14d grasp;
  CarryPosture carry;
  explicit Fixture(const std::string& object, int64_t seed) : Fixture(make_task(object, 1.0, seed)) {}
  explicit Fixture(const Task& task) {
    plan = make_plan(task, runner.grasps(), {}, {});
    grasp = grasp_posture(runner.model(), plan, runner.scene(task.object, 1.0).standard_start().q);
    carry.solve(runner.model(), plan, grasp);
  }
};

// The stool's goal that landscape seed 102 drew before the sampler kept 0.03 from a singularity
// (env/workspace.h): its path takes the right arm to 0.007. Given directly, as a plan from another
// planner may be, the carry's posture must still keep off the singularity.
Task near_singular_stool(double mass) {
  Task t = make_task("stool", mass, 102);
  t.goal.p = Eigen::Vector3d(0.006890219750192661, 0.28273563469063323, 0.56404890864867263);
  t.goal.q = Eigen::Quaterniond(0.96862674420986028, 0, 0, -0.24852008047923599);
  t.waypoint_z = 0.60257439665152668;
  return t;
}

TEST(CarryPosture, HoldsBothHandsOnThePlansPathInsideTheMargins) {
  // Landscape goal 103 turns the monitor's right wrist onto its margin for most of the carry: the
  // solve must reach the hand's pose with that joint held on its bound. (Goal 102 did so to the
  // stockpot's before its right hand's half turn; now it keeps its margins as the others do.)
  const std::pair<std::string, int64_t> goals[] = {
      {"monitor", 40002}, {"stockpot", 40002}, {"chair", 40002}, {"monitor", 103}, {"stockpot", 102}};
  for (const auto& [object, seed] : goals) {
    Fixture f(object, seed);
    int on_bound = 0;
    ASSERT_FALSE(f.carry.empty());
    PlanSample ref;
    f.plan.sample(f.carry.t_start(), &ref);
    EXPECT_EQ(ref.stage, kPick) << object;
    const double h = (f.carry.t_end() - f.carry.t_start()) / (CarryPosture::kKnots - 1);
    for (int k = 0; k < CarryPosture::kKnots; ++k) {
      const double t = f.carry.t_start() + h * k;
      Vector14d q;
      f.carry.at(t, &q);
      f.plan.sample(t, &ref);
      for (int a = 0; a < 2; ++a) {
        ArmDynamics d;
        f.runner.model().arm(a).compute(q.segment<7>(7 * a), Vector7d::Zero(), 0.04, &d);
        EXPECT_LT((ref.ee[a].pose.p - d.tool.translation()).norm(), 5e-4) << object << " knot " << k << " arm " << a;
        EXPECT_LT(ref.ee[a].pose.q.angularDistance(Eigen::Quaterniond(d.tool.linear())), 5e-3)
            << object << " knot " << k << " arm " << a;
        const ArmLimits& l = f.runner.model().arm(a).limits();
        for (int j = 0; j < 7; ++j) {
          EXPECT_GE(q[7 * a + j], l.q_min[j] + kPostureMargin - 1e-9) << object << " knot " << k << " joint " << j;
          EXPECT_LE(q[7 * a + j], l.q_max[j] - kPostureMargin + 1e-9) << object << " knot " << k << " joint " << j;
          on_bound += q[7 * a + j] > l.q_max[j] - kPostureMargin - 1e-6 || q[7 * a + j] < l.q_min[j] + kPostureMargin + 1e-6;
        }
      }
    }
    if (object == "monitor" && seed < 200) {
      EXPECT_GE(on_bound, 10) << object << " " << seed << ": a joint on its margin bound";
    }
  }
}

TEST(CarryPosture, FeedsForwardTheSplinesOwnVelocityAndAcceleration) {
  Fixture f("monitor", 40002);
  const double eps = 1e-5;
  double moved = 0;
  for (double t = f.carry.t_start() + 0.013; t < f.carry.t_end() - 0.01; t += 0.137) {
    Vector14d q, qd, qdd, qm, qdm, qp, qdp;
    f.carry.at(t, &q, &qd, &qdd);
    f.carry.at(t - eps, &qm, &qdm);
    f.carry.at(t + eps, &qp, &qdp);
    EXPECT_LT((qd - (qp - qm) / (2 * eps)).cwiseAbs().maxCoeff(), 1e-6) << "t " << t;
    EXPECT_LT((qdd - (qdp - qdm) / (2 * eps)).cwiseAbs().maxCoeff(), 1e-4) << "t " << t;
    moved = std::max(moved, qd.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(moved, 0.05);  // rad/s: the path does move
  // At rest at both ends, as the plan is; clamped outside.
  Vector14d q0, qd0, qdd0, q1, qd1, qdd1, qe;
  f.carry.at(f.carry.t_start(), &q0, &qd0, &qdd0);
  f.carry.at(f.carry.t_end(), &q1, &qd1, &qdd1);
  EXPECT_EQ(qd0.norm() + qd1.norm() + qdd0.norm() + qdd1.norm(), 0.0);
  f.carry.at(f.carry.t_end() + 5, &qe);
  EXPECT_EQ(qe, q1);
}

TEST(CarryPosture, StartsAtTheContactPostureAndEndsOnThePath) {
  Fixture f("monitor", 40002);
  Vector14d contact = f.grasp;
  contact[0] += 0.03;
  contact[13] -= 0.02;
  Vector14d q, qd, qdd, path;
  f.carry.reference(f.carry.t_start(), contact, &q, &qd, &qdd);
  EXPECT_LT((q - contact).cwiseAbs().maxCoeff(), 1e-3);  // the first knot is the grasp's, re-solved
  f.carry.reference(f.carry.t_end(), contact, &q, &qd, &qdd);
  f.carry.at(f.carry.t_end(), &path);
  EXPECT_EQ(q, path);
  // Halfway, half the offset is left (smoothstep at 1/2), and it fades at -1.5 offset/T.
  const double T = f.carry.t_end() - f.carry.t_start(), mid = f.carry.t_start() + 0.5 * T;
  f.carry.reference(mid, contact, &q, &qd, &qdd);
  Vector14d pq, pqd;
  f.carry.at(mid, &path, &pqd);
  EXPECT_NEAR(q[0] - path[0], 0.5 * 0.03, 1e-3);
  EXPECT_NEAR(q[13] - path[13], -0.5 * 0.02, 1e-3);
  EXPECT_NEAR(qd[0] - pqd[0], -1.5 * 0.03 / T, 1e-6);
}

// The pull toward the grasp's posture led the stool's right arm on the old landscape goal 102 into a
// singularity at the end of the place (sigma_min 0.007 at its last knot found): no knot is taken
// that close to one, there or on the other goals.
TEST(CarryPosture, KeepsEveryKnotAwayFromASingularity) {
  const std::pair<std::string, int64_t> goals[] = {{"stool", -1}, {"monitor", 103}, {"stockpot", 102}, {"chair", 40002}};
  for (const auto& [object, seed] : goals) {
    Fixture f(seed < 0 ? near_singular_stool(1.0) : make_task(object, 1.0, seed));
    const double h = (f.carry.t_end() - f.carry.t_start()) / (CarryPosture::kKnots - 1);
    double worst = 1e9;
    for (int k = 0; k < CarryPosture::kKnots; ++k) {
      Vector14d q;
      f.carry.at(f.carry.t_start() + h * k, &q);
      for (int a = 0; a < 2; ++a)
        worst = std::min(worst, CarryPosture::smallest_singular_value(f.runner.model().arm(a), q.segment<7>(7 * a)));
    }
    std::printf("%s goal %lld: smallest singular value over the knots %.4f\n", object.c_str(), (long long)seed, worst);
    EXPECT_GE(worst, CarryPosture::kKnotSigmaMin) << object << " " << seed;
  }
}

// In closed loop that stool (the old goal 102) at 5 kg, 100000 N/m, ideal: dropped (knocked 17 cm off its goal in the
// settle) when its path ran into the singularity; placed without it.
TEST(CarryPosture, InClosedLoopTheStoolNearASingularityIsPlacedAwayFromIt) {
  EpisodeRunner runner;
  FixedStiffness K(parse_stiffness("100000,100000,100000,10000,10000,10000"));
  EpisodeConfig c;
  c.task = near_singular_stool(5.0);
  const EpisodeResult r = runner.run(c, K);
  std::printf("stool 5 kg, the old goal 102, 100000 N/m: tracking %.4f m, %s, %.1f N\n", r.metrics.tracking_error(),
              r.metrics.dropped() ? "dropped" : "held", r.metrics.max_internal_force());
  EXPECT_FALSE(r.metrics.dropped());
  EXPECT_TRUE(r.metrics.success());
  EXPECT_EQ(r.metrics.infeasible_ticks(), 0);
  EXPECT_LT(r.metrics.max_internal_force(), 100.0);
}

// The 0.5 kg monitor on landscape goal 104, 100000 N/m, ideal: with the contact posture held, the
// redundancy lags the carry and the object tracks at 0.98 mm; along the plan's postures, 0.35 mm.
// (The first case, goal 40002 at 1.8 against 0.3 mm, came within 0.03 of a singularity and is no
// longer drawn: env/workspace.h. Over 15 goals the plan's postures give 0.55 mm, the contact's 0.62.)
TEST(CarryPosture, InClosedLoopTheMonitorTracksFarBetterAlongThePlansPostures) {
  EpisodeRunner runner;
  FixedStiffness K(parse_stiffness("100000,100000,100000,10000,10000,10000"));
  double e[2];
  for (int i = 0; i < 2; ++i) {
    EpisodeConfig c;
    c.task = make_task("monitor", 0.5, 104);
    c.controller.posture = i == 0 ? PostureReference::kGrasp : PostureReference::kPlan;
    const EpisodeResult r = runner.run(c, K);
    EXPECT_FALSE(r.metrics.dropped());
    EXPECT_EQ(r.metrics.infeasible_ticks(), 0);
    e[i] = r.metrics.tracking_error();
  }
  std::printf("monitor 0.5 kg, goal 104, 100000 N/m: tracking %.5f m with the contact posture held, %.5f m along the plan\n",
              e[0], e[1]);
  EXPECT_LT(e[1], 0.5 * e[0]);
}

}  // namespace
}  // namespace davil
