// Task fidelity pieces on their own: the all-T and carry metrics and the drop/success rules on
// synthetic ticks, the real condition's delay, friction and noise, the episode CSV, and the
// workspace sampler's goals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "controller/carry_posture.h"
#include "controller/episode_metrics.h"
#include "env/episode_csv.h"
#include "env/episode_runner.h"
#include "env/workspace.h"
#include "sim_server/arm_condition.h"
#include "sim_server/command_guard.h"

namespace davil {
namespace {

PlanSample at_stage(int stage, double ref_x) {
  PlanSample r;
  r.stage = stage;
  r.object.pose.p = Eigen::Vector3d(ref_x, 0, 0);
  return r;
}

Pose at(double x) {
  Pose p;
  p.p = Eigen::Vector3d(x, 0, 0);
  return p;
}

TEST(TaskFidelity, MetricsOverAllTicksAndOverTheCarry) {
  EpisodeMetrics m;
  ControlOutput out;
  // 2 grasp ticks (error 0.01), 2 pick (0.02), 1 place (0.04), 1 settle (0.10).
  m.add(at_stage(kGrasp, 0), at(0.01), 0, out);
  m.add(at_stage(kGrasp, 0), at(0.01), 0, out);
  m.add(at_stage(kPick, 0), at(0.02), 3.0, out);
  m.add(at_stage(kPick, 0), at(-0.02), -7.0, out);
  out.qp_status = 1;
  m.add(at_stage(kPlace, 0), at(0.04), 2.0, out);
  out.qp_status = 2;
  out.tau[3] = -50;
  m.add(at_stage(kSettle, 0), at(0.10), 1.0, out);
  EXPECT_EQ(m.ticks(), 6);
  EXPECT_EQ(m.carry_ticks(), 3);
  EXPECT_NEAR(m.tracking_error(), (0.01 + 0.01 + 0.02 + 0.02 + 0.04 + 0.10) / 6, 1e-15);
  EXPECT_NEAR(m.carry_error(), (0.02 + 0.02 + 0.04) / 3, 1e-15);
  EXPECT_EQ(m.infeasible_ticks(), 2);
  EXPECT_EQ(m.max_internal_force(), 7.0);
  EXPECT_EQ(m.max_abs_torque(), 50.0);
  EXPECT_FALSE(m.dropped());
  m.finish(at(0.02), at(0.0));
  EXPECT_TRUE(m.success());  // 2 cm from the goal, never dropped
  m.finish(at(0.031), at(0.0));
  EXPECT_FALSE(m.success());  // 3.1 cm: not placed
  // A grasp-stage error never counts as a drop; a carry error above 15 cm does.
  EpisodeMetrics d;
  d.add(at_stage(kGrasp, 0), at(0.5), 0, out);
  EXPECT_FALSE(d.dropped());
  d.add(at_stage(kPick, 0), at(0.151), 0, out);
  EXPECT_TRUE(d.dropped());
  d.finish(at(0.0), at(0.0));
  EXPECT_FALSE(d.success());
}

TEST(TaskFidelity, InternalForceSignsSqueezeAndStretch) {
  std::array<Pose, 2> tool{at(0.0), at(0.4)};  // left hand at x = 0, right at x = 0.4
  std::array<Vector6d, 2> w{Vector6d::Zero(), Vector6d::Zero()};
  w[0][0] = -10;  // the left hand presses back on its wrist along -axis: squeezing
  w[1][0] = 10;
  EXPECT_NEAR(internal_force(tool, w), 10.0, 1e-12);
  w[0][0] = 10, w[1][0] = -10;
  EXPECT_NEAR(internal_force(tool, w), -10.0, 1e-12);
  w[0][0] = 5, w[1][0] = 5;  // both pulled the same way: a net load, no internal force
  EXPECT_NEAR(internal_force(tool, w), 0.0, 1e-12);
}

TEST(TaskFidelity, RealConditionDelaysCommandsByOneTick) {
  GuardLimits l;
  l.delay_ticks = 1;
  CommandGuard g(l);
  Vector14d zero = Vector14d::Zero();
  std::array<Vector14d, 3> tau;
  for (int t = 0; t < 3; ++t) tau[t] = Vector14d::Constant(0.5 * (t + 1));
  TorqueCommand c;
  c.num_joints = kDof;
  c.finger_width = {0.08, 0.08};
  c.finger_force = {70, 70};
  c.state_tick = 0;
  c.tau = tau[0].data();
  ASSERT_EQ(g.submit(c, 0), Verdict::kAccepted);
  g.input(0, zero, zero, zero);
  EXPECT_TRUE(g.fallback());  // nothing answers a state at least one tick old yet
  c.state_tick = 1;
  c.tau = tau[1].data();
  g.submit(c, 1);
  SimInput in = g.input(1, zero, zero, zero);
  EXPECT_FALSE(g.fallback());
  EXPECT_EQ(in.tau[0], 0.5);  // the command answering tick 0 acts at tick 1
  c.state_tick = 2;
  c.tau = tau[2].data();
  g.submit(c, 2);
  EXPECT_EQ(g.input(2, zero, zero, zero).tau[0], 1.0);
  l.delay_ticks = 0;
  CommandGuard now(l);
  c.state_tick = 0;
  c.tau = tau[0].data();
  now.submit(c, 0);
  EXPECT_EQ(now.input(0, zero, zero, zero).tau[0], 0.5);  // ideal: at once
}

TEST(TaskFidelity, FrictionOpposesMotionAndOnlyInTheRealScene) {
  Vector7d still = Vector7d::Zero();
  EXPECT_LT(gaz_friction(still).cwiseAbs().maxCoeff(), 1e-12);  // zero at rest by construction
  Vector7d moving = Vector7d::Constant(0.5);
  Vector7d f = gaz_friction(moving);
  for (int j = 0; j < 7; ++j) EXPECT_GT(f[j], 0.05) << j;  // the motor spends torque on it
  for (bool on : {false, true}) {
    Scene sc({default_models_dir(), "crate", 1.0, on});
    Vector14d qd = Vector14d::Constant(0.3);
    sc.set_arm_state(sc.standard_start().q, qd, {0.08, 0.08});
    SimInput in;
    in.tau = sc.bias();
    sc.step(in);
    if (!on) {
      EXPECT_EQ(sc.friction().cwiseAbs().maxCoeff(), 0.0);
    } else {
      Vector7d expect = -gaz_friction(qd.head<7>());
      EXPECT_LT((sc.friction().head<7>() - expect).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(TaskFidelity, NoiseIsSeededAndOnlyInTheRealCondition) {
  SimState s0;
  s0.q.setConstant(0.3);
  for (int a = 0; a < 2; ++a) s0.tool_pose[a].setZero(), s0.wrench[a].setZero();
  auto draw = [&](const std::string& cond, uint64_t seed) {
    MeasurementNoise n(ArmCondition::by_name(cond));
    n.reset(seed);
    SimState s = s0;
    n.apply(&s);
    return s;
  };
  EXPECT_EQ(draw("ideal", 1).q, s0.q);
  SimState a = draw("real", 1), b = draw("real", 1), c = draw("real", 2);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.qd, b.qd);
  EXPECT_NE(a.q, c.q);
  double dq = (a.q - s0.q).cwiseAbs().maxCoeff();
  EXPECT_GT(dq, 1e-6);
  EXPECT_LT(dq, 1e-3);  // ~1e-4 rad
  EXPECT_THROW(ArmCondition::by_name("lab"), std::invalid_argument);
}

TEST(TaskFidelity, CsvRoundTripAndColumnOrder) {
  const std::string want =
      "method,object,mass,condition,seed,grasp,goal_x,goal_y,goal_z,goal_yaw,waypoint_z,tracking_error,carry_error,"
      "ee_error_l,ee_error_r,max_object_error,success,dropped,infeasible_ticks,max_abs_torque,max_internal_force,wall_s";
  EXPECT_EQ(episode_csv_header().rfind(want, 0), 0u);
  EpisodeRow r;
  r.method = "qp";
  r.object = "stool";
  r.mass = 2.5;
  r.condition = "real";
  r.seed = 42;
  r.tracking_error = 0.0123456;
  r.success = 1;
  r.k[2] = 1600;
  EpisodeRow back = parse_csv_row(to_csv(r), 2);
  EXPECT_EQ(back.key(), r.key());
  EXPECT_NEAR(back.tracking_error, r.tracking_error, 1e-7);
  EXPECT_EQ(back.k[2], 1600);
  EXPECT_THROW(parse_csv_row("qp,stool,2.5", 3), std::runtime_error);
  std::string bad = to_csv(r);
  bad.replace(bad.find(",42,"), 4, ",x,");
  EXPECT_THROW(parse_csv_row(bad, 4), std::runtime_error);
}

TEST(TaskFidelity, SampledGoalsLieInTheMeasuredWorkspace) {
  Workspace ws;
  auto boxes = load_workspace(default_workspace_path());
  for (const auto& [object, box] : boxes) {
    Pose start = ws.start(object);
    int pair = ws.reachable(object, 0, start).ok ? 0 : 1;
    EXPECT_TRUE(ws.reachable(object, pair, start).ok) << object;  // every object starts graspable
    Pose far = start;
    far.p.x() = 2.0;
    Reach r = ws.reachable(object, 0, far);
    EXPECT_FALSE(r.ok) << object;
    EXPECT_NE(r.why.find("out of reach"), std::string::npos) << r.why;
    Pose low = start;
    low.p.z() -= 0.01;
    EXPECT_FALSE(ws.reachable(object, pair, low).ok) << object;  // below its resting height
    // 1000 goals: inside the box, above the table, and the joint solution checked in MuJoCo (its
    // own kinematics, not KDL's): both tool sites on their grasp poses, joints inside the margins.
    Scene sc({default_models_dir(), object, 1.0});
    DualArmModel model;
    const GraspPair& gp = ws.grasps().pair(object, pair);
    double worst_p = 0, worst_r = 0;
    for (int i = 0; i < 1000; ++i) {
      GoalDraw d = ws.sample(object, pair, box, uint64_t(i));
      ASSERT_TRUE(box.contains(start, d.goal)) << object << " goal " << i;
      ASSERT_GE(d.goal.p.z(), start.p.z() - 1e-12);
      ASSERT_GE(d.waypoint_z, start.p.z() + Workspace::kMinWaypointRise - 1e-12);
      // Every rejected candidate is counted once, under the check that failed it.
      int rejected = 0;
      for (const auto& [why, n] : d.rejected) {
        rejected += n;
        ASSERT_TRUE(why.rfind("goal: ", 0) == 0 || why.rfind("pick path: ", 0) == 0 || why.rfind("place path: ", 0) == 0)
            << why;
      }
      ASSERT_EQ(rejected, d.tries - 1) << object << " goal " << i;
      Reach r = ws.reachable(object, pair, d.goal);
      ASSERT_TRUE(r.ok) << object << " goal " << i << ": " << r.why;
      if (i < 50) {
        ASSERT_TRUE(ws.path_reachable(object, pair, d.goal, d.waypoint_z).ok) << object << " goal " << i;
      }
      sc.set_arm_state(r.q, Vector14d::Zero(), {0.04, 0.04});
      SimState st = sc.state();
      for (int a = 0; a < 2; ++a) {
        Pose want = d.goal * (a == 0 ? gp.left : gp.right), got = Pose::from7(st.tool_pose[a].data());
        worst_p = std::max(worst_p, (want.p - got.p).norm());
        worst_r = std::max(worst_r, want.q.angularDistance(got.q));
        const ArmLimits& l = model.arm(a).limits();
        for (int j = 0; j < 7; ++j) {
          ASSERT_GE(r.q[7 * a + j], l.q_min[j] + Workspace::kJointMargin - 1e-12);
          ASSERT_LE(r.q[7 * a + j], l.q_max[j] - Workspace::kJointMargin + 1e-12);
        }
        ASSERT_GE(CarryPosture::smallest_singular_value(model.arm(a), r.q.segment<7>(7 * a)), Workspace::kSingularMargin)
            << object << " goal " << i << " arm " << a;
      }
      // No hand or finger on its own arm (bodies l_* with l_*, r_* with r_*), in MuJoCo's geometry.
      const mjModel* m = sc.model();
      const mjData* dd = sc.data();
      for (int c = 0; c < dd->ncon; ++c) {
        const char* b1 = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[dd->contact[c].geom1]);
        const char* b2 = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[dd->contact[c].geom2]);
        if (dd->contact[c].dist > 0 || !b1 || !b2) continue;
        ASSERT_FALSE((b1[0] == 'l' || b1[0] == 'r') && b1[1] == '_' && b1[0] == b2[0] && b2[1] == '_')
            << object << " goal " << i << ": " << b1 << " touches " << b2;
      }
    }
    EXPECT_LT(worst_p, 1e-3) << object;  // IK tolerance 0.5 mm
    EXPECT_LT(worst_r, 1e-2) << object;  // and 0.005 rad
    std::printf("%-8s 1000 goals: worst tool error in MuJoCo %.2e m, %.2e rad\n", object.c_str(), worst_p, worst_r);
  }
}

// Two goals the sampler drew before it kept off singularities and own-arm contact, given directly:
// the stool's old landscape goal 102 takes its right arm to 0.007 on the place (it dropped from
// 25600 N/m up), the laptop's old held-out goal 5013 puts the left hand on its own link 5 (it dropped
// at 2.5 and 5 kg, 100000 N/m). Both are now rejected, each for its own reason.
TEST(TaskFidelity, GoalsNearASingularityOrWithAHandOnItsOwnArmAreRejected) {
  Workspace ws;
  Pose stool;
  stool.p = Eigen::Vector3d(0.006890219750192661, 0.28273563469063323, 0.56404890864867263);
  stool.q = Eigen::Quaterniond(0.96862674420986028, 0, 0, -0.24852008047923599);
  Reach r = ws.path_reachable("stool", 0, stool, 0.60257439665152668);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("near a singularity"), std::string::npos) << r.why;
  Pose laptop;
  laptop.p = Eigen::Vector3d(0.14778014696163855, 0.12447742325550476, 0.54460719505881194);
  laptop.q = Eigen::Quaterniond(0.96214565079383541, 0, 0, -0.27253577133746504);
  r = ws.path_reachable("laptop", 0, laptop, 0.42117031223744716);
  std::printf("stool's old goal 102: %s; laptop's old goal 5013: %s\n", ws.path_reachable("stool", 0, stool, 0.60257439665152668).why.c_str(),
              r.why.c_str());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("a hand touches its own arm"), std::string::npos) << r.why;
}

TEST(TaskFidelity, MetricMatchesAHandComputationOnARecordedEpisode) {
  EpisodeRunner runner;
  EpisodeConfig c;
  c.task = make_task("laptop", 2.5, 9);
  Scene& sc = runner.scene("laptop", 2.5);
  double sum = 0, carry = 0;
  int64_t n = 0, n_carry = 0;
  // on_command sees each tick's reference before the step, with the scene still at that tick.
  c.on_command = [&](int64_t, const PlanSample& ref, ControlOutput&) {
    Eigen::Vector3d p(sc.data()->qpos[sc.object_qpos()], sc.data()->qpos[sc.object_qpos() + 1], sc.data()->qpos[sc.object_qpos() + 2]);
    double e = (ref.object.pose.p - p).norm();
    sum += e;
    ++n;
    if (ref.stage == kPick || ref.stage == kPlace) carry += e, ++n_carry;
  };
  FixedStiffness K(default_stiffness());
  EpisodeResult r = runner.run(c, K);
  ASSERT_EQ(n, r.metrics.ticks());
  EXPECT_EQ(n, 9700);  // all T: 1.5 + 1.0 + 0.7 + 3 + 3 + 0.5 s at 1 kHz
  EXPECT_EQ(n_carry, 6000);
  EXPECT_NEAR(r.metrics.tracking_error(), sum / double(n), 1e-15);
  EXPECT_NEAR(r.metrics.carry_error(), carry / double(n_carry), 1e-15);
}

TEST(TaskFidelity, ReachableGoalsRunToSuccess) {
  // The reachable check against the physics: five sampled goals per object, run at 1 kg with
  // K = 3200 N/m / 320 Nm/rad (the landscape places every object there at 0.5 and 5 kg; at the
  // default 1500/150 one laptop goal of these ends 3.2 cm off, sag rather than reach), are all
  // carried there and placed.
  EpisodeRunner runner;
  Workspace ws;
  auto boxes = load_workspace(default_workspace_path());
  FixedStiffness K(parse_stiffness("3200,3200,3200,320,320,320"));
  for (const auto& [object, box] : boxes) {
    int pair = ws.reachable(object, 0, ws.start(object)).ok ? 0 : 1;
    for (int i = 0; i < 5; ++i) {
      EpisodeConfig c;
      c.task = make_task(ws, box, object, 1.0, 300 + i, pair);
      EpisodeResult r = runner.run(c, K);
      EXPECT_TRUE(r.metrics.success()) << object << " goal " << i << ": final error " << r.metrics.final_goal_error()
                                       << " m, tracking " << r.metrics.tracking_error() << " m";
    }
  }
}

TEST(TaskFidelity, RealConditionEpisodesAreSeededAndDiffer) {
  EpisodeRunner runner;
  FixedStiffness K(default_stiffness());
  auto run = [&](const std::string& cond, int64_t seed, double* seen_noise) {
    EpisodeConfig c;
    c.task = make_task("crate", 1.0, 5);
    c.task.seed = seed;  // the same goal; the noise follows the seed
    c.condition = ArmCondition::by_name(cond);
    Scene& sc = runner.scene("crate", 1.0, c.condition.joint_friction);
    double worst = 0;
    c.input_hook = [&](ControlInput& in) {
      // What the controller sees against the simulator's truth at the same tick.
      worst = std::max(worst, (in.q - sc.state().q).cwiseAbs().maxCoeff());
    };
    EpisodeResult r = runner.run(c, K);
    if (seen_noise) *seen_noise = worst;
    return r.metrics;
  };
  double noise_ideal = 0, noise_real = 0;
  EpisodeMetrics a = run("real", 11, &noise_real), b = run("real", 11, nullptr), d = run("real", 12, nullptr),
                 i = run("ideal", 11, &noise_ideal);
  EXPECT_EQ(a.torque_digest(), b.torque_digest());  // bit-identical with one seed
  EXPECT_EQ(a.tracking_error(), b.tracking_error());
  EXPECT_NE(a.torque_digest(), d.torque_digest());  // another noise draw
  EXPECT_NE(a.torque_digest(), i.torque_digest());
  EXPECT_EQ(noise_ideal, 0.0);
  EXPECT_GT(noise_real, 1e-4);  // ~4 sigma of 1e-4 rad over 9700 x 14 draws
  EXPECT_LT(noise_real, 1e-3);
  EXPECT_TRUE(a.success());
}

}  // namespace
}  // namespace davil
