// The cooperative impedance task (controller/cooperative_task.h) against hand computations: a
// rigid error moves both hands as one body and meets no internal impedance; a squeeze moves the
// object not at all and meets only the soft internal impedance, capped at every K of the bins;
// and in closed loop, the stiffest K holds an object the per-hand law drops.
#include <gtest/gtest.h>

#include <random>

#include "controller/cooperative_task.h"
#include "env/episode_runner.h"
#include "env/workspace.h"
#include "tests/random_control_input.h"

namespace davil {
namespace {

// Both hands' impedance terms at a random state, their errors replaced by the given ones.
struct Hands {
  std::array<ArmDynamics, 2> dyn;
  std::array<ImpedanceTerms, 2> terms;
  std::array<Eigen::Vector3d, 2> p;
};
Hands random_hands(std::mt19937& rng, const Vector6d& K) {
  static const DualArmModel model;
  const ControlInput in = random_control_input(model, rng);
  Hands h;
  model.compute(in.q, in.qd, in.finger_width, &h.dyn);
  for (int a = 0; a < 2; ++a) {
    impedance_terms(h.dyn[a], in.qd.segment<7>(7 * a), in.ref.ee[a], K, &h.terms[a]);
    h.p[a] = h.dyn[a].tool.translation();
  }
  return h;
}

TEST(CooperativeTask, TheGraspBlockMovesAWrenchToTheObjectsCentre) {
  const Eigen::Vector3d r(0.3, -0.2, 0.1), f(1.0, 2.0, -3.0), tau(0.5, -0.1, 0.2);
  Vector6d w;
  w << f, tau;
  const Vector6d o = grasp_block(r) * w;
  EXPECT_LT((o.head<3>() - f).norm(), 1e-15);
  EXPECT_LT((o.tail<3>() - (tau + r.cross(f))).norm(), 1e-15);
}

TEST(CooperativeTask, ARigidErrorMovesBothHandsAsOneBodyAndMeetsNoInternalImpedance) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.01);
  Vector6d K;
  K << 100000, 100000, 100000, 10000, 10000, 10000;
  for (int k = 0; k < 50; ++k) {
    Hands h = random_hands(rng, K);
    const Eigen::Vector3d c = 0.5 * (h.p[0] + h.p[1]);
    // The object displaced by (delta, theta) and moving at (v, w) relative to its reference: each
    // hand's error is the rigid motion at its own point.
    const Eigen::Vector3d delta(n(rng), n(rng), n(rng)), theta(n(rng), n(rng), n(rng));
    const Eigen::Vector3d v(n(rng), n(rng), n(rng)), w(n(rng), n(rng), n(rng));
    for (int a = 0; a < 2; ++a) {
      const Eigen::Vector3d r = h.p[a] - c;
      h.terms[a].e << delta + theta.cross(r), theta;
      h.terms[a].ed << v + w.cross(r), w;
    }
    // A sudden error on a grasp that carried no load: the load filter has only just started to see it.
    CooperativeTerms out;
    out.load_started = true;
    const CooperativeConfig cfg;
    cooperative_accelerations(h.p, h.terms, {K, K}, cfg, 0.001, &out);
    for (int a = 0; a < 2; ++a) EXPECT_LT(out.internal[a].norm(), 1e-6) << k;
    // The motion part (all but the load's share, Lambda_a^-1 G_a' share) moves one body: equal
    // angular accelerations, and the hands' linear ones differ by alpha x (p_L - p_R).
    const std::array<Matrix6d, 2> G{grasp_block(h.p[0] - c), grasp_block(h.p[1] - c)};
    const Vector6d share = (G[0] * G[0].transpose() + G[1] * G[1].transpose()).ldlt().solve(out.load);
    const Vector6d l = out.xdd[0] - h.terms[0].Lambda_inv * G[0].transpose() * share;
    const Vector6d r = out.xdd[1] - h.terms[1].Lambda_inv * G[1].transpose() * share;
    const Eigen::Vector3d alpha = out.object_acceleration.tail<3>();
    EXPECT_LT((l.tail<3>() - r.tail<3>()).norm(), 1e-9 * (1 + alpha.norm())) << k;
    EXPECT_LT((l.head<3>() - r.head<3>() - alpha.cross(h.p[0] - h.p[1])).norm(), 1e-9 * (1 + l.norm())) << k;
    // The object wrench is the paper's per-hand wrench summed through the grasp: sum G_a (K e_a + D_a ed_a).
    // Of it, one tick's worth (dt / load_filter_s) is taken as load; the rest accelerates the object.
    Vector6d wrench = Vector6d::Zero();
    Matrix6d lambda_o = Matrix6d::Zero();
    for (int a = 0; a < 2; ++a) {
      wrench += G[a] * (K.cwiseProduct(h.terms[a].e) + h.terms[a].D * h.terms[a].ed);
      lambda_o += G[a] * h.terms[a].Lambda * G[a].transpose();
    }
    const double taken = 0.001 / cfg.load_filter_s;
    EXPECT_LT((out.load - taken * wrench).norm(), 1e-9 * wrench.norm()) << k;
    EXPECT_LT((lambda_o * out.object_acceleration - (1 - taken) * wrench).norm(), 1e-6 * wrench.norm()) << k;
    EXPECT_GT(out.object_acceleration.norm(), 1.0) << k;  // the errors do move the object
  }
}

TEST(CooperativeTask, ASqueezeMovesNothingButMeetsTheInternalImpedanceCappedAtEveryK) {
  std::mt19937 rng(4);
  const CooperativeConfig cfg;
  for (double k_t : {100.0, 1600.0, 25600.0, 100000.0}) {
    Vector6d K;
    K << k_t, k_t, k_t, k_t / 10, k_t / 10, k_t / 10;
    for (double d : {0.001, 0.01, 0.1}) {
      Hands h = random_hands(rng, K);
      const Eigen::Vector3d axis = (h.p[1] - h.p[0]).normalized();
      // Each hand pushed d toward the other, at rest: the object's shape would have to change.
      h.terms[0].e << d * axis, Eigen::Vector3d::Zero();
      h.terms[1].e << -d * axis, Eigen::Vector3d::Zero();
      h.terms[0].ed.setZero();
      h.terms[1].ed.setZero();
      CooperativeTerms out;
      cooperative_accelerations(h.p, h.terms, {K, K}, cfg, 0.001, &out);
      EXPECT_LT(out.object_acceleration.norm(), 1e-9) << k_t << " " << d;
      const double want = std::min(std::min(k_t, cfg.k_internal_max[0]) * d, cfg.f_internal_max);
      for (int a = 0; a < 2; ++a) {
        EXPECT_NEAR(out.internal[a].head<3>().norm(), want, 1e-9 * want) << k_t << " " << d;
        EXPECT_LE(out.internal[a].head<3>().norm(), cfg.f_internal_max + 1e-9);
        // The hand is asked for the internal wrench's acceleration, and only for it.
        EXPECT_LT((out.xdd[a] - h.terms[a].Lambda_inv * out.internal[a]).norm(), 1e-9 * (1 + out.xdd[a].norm()));
      }
      // Toward each other: the left hand's internal force along +axis, the right's along -axis.
      EXPECT_GT(out.internal[0].head<3>().dot(axis), 0);
      EXPECT_LT(out.internal[1].head<3>().dot(axis), 0);
    }
  }
}

// A held load (both hands sagging alike, at rest, for 2 s): the filter takes it all as load, the
// object is no longer accelerated, and each hand is asked to carry half of it, whatever its arm's
// inertia. Under a one-body split each hand would carry Lambda_a G_a' Lambda_o^-1 w, in proportion
// to its own arm's inertia (the two arms' Lambda differ at these random states).
TEST(CooperativeTask, AHeldLoadIsSharedEquallyWhateverTheArmsInertia) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> sag(0.001, 0.03);
  const CooperativeConfig cfg;
  for (double k_t : {100.0, 1600.0, 25600.0, 100000.0}) {
    Vector6d K;
    K << k_t, k_t, k_t, k_t / 10, k_t / 10, k_t / 10;
    Hands h = random_hands(rng, K);
    const Eigen::Vector3d d(0, 0, sag(rng));  // the references above the hands: lift
    for (int a = 0; a < 2; ++a) {
      h.terms[a].e << d, Eigen::Vector3d::Zero();
      h.terms[a].ed.setZero();
    }
    CooperativeTerms out;
    for (int t = 0; t < 2000; ++t) cooperative_accelerations(h.p, h.terms, {K, K}, cfg, 0.001, &out);
    const Eigen::Vector3d w = 2.0 * k_t * d;  // the object force: both hands' K d
    EXPECT_LT(out.object_acceleration.norm(), 1e-4 * w.norm() / 10) << k_t;
    const Vector6d l = h.terms[0].Lambda * out.xdd[0], r = h.terms[1].Lambda * out.xdd[1];
    EXPECT_LT((l.head<3>() - 0.5 * w).norm(), 1e-3 * w.norm()) << k_t;
    EXPECT_LT((r.head<3>() - 0.5 * w).norm(), 1e-3 * w.norm()) << k_t;
    // No hand is asked to twist the object against the other (the load has no torque about c).
    EXPECT_LT((l.tail<3>() + r.tail<3>()).norm(), 1e-3 * w.norm()) << k_t;
    // The split this replaces puts the load where the inertia is: the hands' shares differ.
    Matrix6d lambda_o = Matrix6d::Zero();
    const Eigen::Vector3d c = 0.5 * (h.p[0] + h.p[1]);
    const std::array<Matrix6d, 2> G{grasp_block(h.p[0] - c), grasp_block(h.p[1] - c)};
    for (int a = 0; a < 2; ++a) lambda_o += G[a] * h.terms[a].Lambda * G[a].transpose();
    Vector6d wo;
    wo << w, Eigen::Vector3d::Zero();
    const Vector6d a_o = lambda_o.ldlt().solve(wo);
    const Vector6d l_inertia = h.terms[0].Lambda * G[0].transpose() * a_o;
    EXPECT_GT((l_inertia.head<3>() - 0.5 * w).norm(), 0.02 * w.norm()) << k_t;
  }
}

// The stiffest K of the bins on a carry the per-hand law loses, with the braking rows (goal 40003:
// one of the 7 of 36 unseen goals it drops at 100000 N/m; goal 40001, which it dropped before
// the rows' lead and rate floor, it now places at 92 N): the cooperative task places it with the
// hands barely pressing.
TEST(CooperativeTask, InClosedLoopTheStiffestKHoldsALaptopThePerHandLawDrops) {
  EpisodeRunner runner;
  Vector6d K;
  K << 100000, 100000, 100000, 10000, 10000, 10000;
  FixedStiffness stiff(K);
  EpisodeConfig c;
  c.task = make_task("laptop", 0.5, 40003);
  c.controller.qp.limit_rows = JointLimitRows::kBraking;
  c.controller.posture = PostureReference::kStart;  // the posture that episode was measured with
  // The paper's law as the paper has it: per hand, no load fed forward. (With the load fed forward
  // the per-hand law places this one, but squeezes at 79 N.)
  c.controller.qp.task_space = TaskSpace::kPerHand;
  c.controller.load_feedforward = false;
  const EpisodeMetrics per_hand = runner.run(c, stiff).metrics;
  c.controller.qp.task_space = TaskSpace::kCooperative;
  c.controller.load_feedforward = true;
  const EpisodeMetrics coop = runner.run(c, stiff).metrics;
  std::printf("per hand: tracking %.4f m, dropped %d, squeeze %.1f N, infeasible %lld; cooperative: %.4f m, %d, %.1f N, %lld\n",
              per_hand.tracking_error(), per_hand.dropped(), per_hand.max_internal_force(),
              (long long)per_hand.infeasible_ticks(), coop.tracking_error(), coop.dropped(), coop.max_internal_force(),
              (long long)coop.infeasible_ticks());
  EXPECT_TRUE(per_hand.dropped());
  EXPECT_TRUE(coop.success());
  EXPECT_LT(coop.max_internal_force(), 30.0);  // 19.0 N measured (the laptop's half-turned right grasp)
  EXPECT_EQ(coop.infeasible_ticks(), 0);
  EXPECT_LT(coop.tracking_error(), 0.002);
}

}  // namespace
}  // namespace davil
