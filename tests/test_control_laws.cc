// The control laws against hand computations, and the QP controller's constraints and fallback
// ladder against independent checks: the impedance terms (Lambda, D, f), the conventional IC's
// torque, every solved QP of a recorded stiff 5 kg episode and of random states against the
// joint, velocity, torque and hand-distance limits recomputed from the model, the cutting-plane
// loop, and each rung of the fallback ladder driven by a solver that fails on purpose.
#include <gtest/gtest.h>

#include <random>

#include "controller/dual_active_set_solver.h"
#include "controller/ic_controller.h"
#include "controller/impedance_task.h"
#include "controller/osc_ic_controller.h"
#include "controller/qp_controller.h"
#include "env/episode_runner.h"
#include "env/limit_probe.h"
#include "env/workspace.h"
#include "tests/old_stockpot_grasp.h"
#include "tests/random_control_input.h"
#include "trajectory/motion.h"

namespace davil {
namespace {

TEST(ControlLaws, ImpedanceTermsMatchHandComputation) {
  DualArmModel model;
  std::mt19937 rng(5);
  for (int k = 0; k < 50; ++k) {
    ControlInput in = random_control_input(model, rng);
    std::array<ArmDynamics, 2> dyn;
    model.compute(in.q, in.qd, in.finger_width, &dyn);
    const ArmDynamics& d = dyn[0];
    Vector7d qd = in.qd.head<7>();
    ImpedanceTerms t;
    impedance_terms(d, qd, in.ref.ee[0], in.K[0], &t);
    // Lambda = (J M^-1 J')^-1 by plain inverses.
    Matrix6d Lambda = (d.J * d.M.inverse() * d.J.transpose()).inverse();
    EXPECT_LT((t.Lambda - Lambda).norm(), 1e-8 * Lambda.norm()) << k;
    // D = sqrt(Lambda) sqrt(K) + sqrt(K) sqrt(Lambda) with Eigen's own operator square root.
    Matrix6d sL = Eigen::SelfAdjointEigenSolver<Matrix6d>(Lambda).operatorSqrt();
    Matrix6d sK = in.K[0].cwiseSqrt().asDiagonal();
    Matrix6d D = sL * sK + sK * sL;
    EXPECT_LT((t.D - D).norm(), 1e-8 * D.norm()) << k;
    // Error and wrench: position difference, rotation vector of q_r q^-1, f = D ed + K e.
    Eigen::Quaterniond q(d.tool.linear());
    Eigen::AngleAxisd aa((in.ref.ee[0].pose.q * q.conjugate()).normalized());
    Eigen::Vector3d rotvec = aa.angle() <= M_PI ? Eigen::Vector3d(aa.angle() * aa.axis()) : Eigen::Vector3d((aa.angle() - 2 * M_PI) * aa.axis());
    Vector6d e;
    e << in.ref.ee[0].pose.p - d.tool.translation(), rotvec;
    EXPECT_LT((t.e - e).norm(), 1e-9) << k;
    Vector6d ed = in.ref.ee[0].twist - d.J * qd;
    EXPECT_LT((t.f - (D * ed + in.K[0].asDiagonal() * e)).norm(), 1e-7 * (1 + t.f.norm())) << k;
  }
  // A point mass: Lambda = m I gives D = 2 sqrt(m K), the critically damped value per axis.
  ArmDynamics d;
  d.J.setZero();
  d.J.leftCols<6>().setIdentity();
  d.M.setIdentity();
  d.M *= 4.0;
  d.M(6, 6) = 1.0;
  ImpedanceTerms t;
  Motion ref;
  Vector6d K;
  K << 100, 400, 900, 1, 4, 9;
  impedance_terms(d, Vector7d::Zero(), ref, K, &t);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(t.D(i, i), 2 * std::sqrt(4.0 * K[i]), 1e-9) << i;
}

TEST(ControlLaws, ConventionalIcTorqueMatchesItsFormula) {
  DualArmModel model;
  IcControllerConfig cfg;
  IcController ic(model, cfg);
  std::mt19937 rng(8);
  for (int k = 0; k < 100; ++k) {
    ControlInput in = random_control_input(model, rng);
    Vector14d posture = in.q + 0.2 * Vector14d::Random();
    ic.set_posture(posture);
    ControlOutput out;
    ic.compute(in, &out);
    std::array<ArmDynamics, 2> dyn;
    model.compute(in.q, in.qd, in.finger_width, &dyn);
    for (int a = 0; a < 2; ++a) {
      const ArmDynamics& d = dyn[a];
      Vector7d q = in.q.segment<7>(7 * a), qd = in.qd.segment<7>(7 * a);
      Vector6d e;
      e << in.ref.ee[a].pose.p - d.tool.translation(), rotation_error(in.ref.ee[a].pose.q, Eigen::Quaterniond(d.tool.linear()));
      Vector6d f = in.K[a].cwiseProduct(e) + 2 * in.K[a].cwiseSqrt().cwiseProduct(in.ref.ee[a].twist - d.J * qd);
      // Damped pseudo-inverse from the SVD: V diag(s / (s^2 + lambda^2)) U'.
      Eigen::JacobiSVD<Eigen::Matrix<double, 6, 7>> svd(d.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix<double, 7, 6> pinv = Eigen::Matrix<double, 7, 6>::Zero();
      for (int i = 0; i < 6; ++i) {
        double s = svd.singularValues()[i];
        pinv += s / (s * s + cfg.pinv_damping * cfg.pinv_damping) * svd.matrixV().col(i) * svd.matrixU().col(i).transpose();
      }
      Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Identity() - d.J.transpose() * pinv.transpose();
      Vector7d tau = d.J.transpose() * f + d.h +
                     N * (cfg.k_null * (posture.segment<7>(7 * a) - q) - 2 * std::sqrt(cfg.k_null) * qd);
      EXPECT_LT((out.tau.segment<7>(7 * a) - tau).cwiseAbs().maxCoeff(), 1e-8 * (1 + tau.norm())) << k << " arm " << a;
      EXPECT_EQ(out.D[a], Matrix6d(Vector6d(2 * in.K[a].cwiseSqrt()).asDiagonal()));
    }
    EXPECT_EQ(out.qp_status, -1);
  }
}

TEST(ControlLaws, OperationalSpaceIcTorqueMatchesItsFormula) {
  // ic-osc, computed by hand from the model: Lambda = (J M^-1 J')^-1 by plain inverses,
  // D = sqrt(Lambda) sqrt(K) + sqrt(K) sqrt(Lambda), f = K e + D ed, the dynamically consistent
  // projector N = I - J' Jbar' with Jbar = M^-1 J' Lambda, and
  //   tau = J' f + h + N M (K_null (q_r - q) - 2 sqrt(K_null) qd).
  DualArmModel model;
  OscIcControllerConfig cfg;
  OscIcController osc(model, cfg);
  std::mt19937 rng(11);
  for (int k = 0; k < 100; ++k) {
    ControlInput in = random_control_input(model, rng);
    Vector14d posture = in.q + 0.2 * Vector14d::Random();
    osc.set_posture(posture);
    ControlOutput out;
    osc.compute(in, &out);
    std::array<ArmDynamics, 2> dyn;
    model.compute(in.q, in.qd, in.finger_width, &dyn);
    for (int a = 0; a < 2; ++a) {
      const ArmDynamics& d = dyn[a];
      Vector7d q = in.q.segment<7>(7 * a), qd = in.qd.segment<7>(7 * a);
      const Eigen::Matrix<double, 7, 7> Mi = d.M.inverse();
      const Matrix6d Lambda = (d.J * Mi * d.J.transpose()).inverse();
      const Matrix6d sL = Eigen::SelfAdjointEigenSolver<Matrix6d>(Lambda).operatorSqrt();
      const Matrix6d sK = in.K[a].cwiseSqrt().asDiagonal();
      const Matrix6d D = sL * sK + sK * sL;
      Vector6d e;
      e << in.ref.ee[a].pose.p - d.tool.translation(), rotation_error(in.ref.ee[a].pose.q, Eigen::Quaterniond(d.tool.linear()));
      const Vector6d f = in.K[a].asDiagonal() * e + D * (in.ref.ee[a].twist - d.J * qd);
      const Eigen::Matrix<double, 7, 6> Jbar = Mi * d.J.transpose() * Lambda;
      const Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Identity() - d.J.transpose() * Jbar.transpose();
      const Vector7d kn = cfg.k_null;
      const Vector7d tau = d.J.transpose() * f + d.h +
                           N * (d.M * (kn.cwiseProduct(posture.segment<7>(7 * a) - q) - 2 * kn.cwiseSqrt().cwiseProduct(qd)));
      EXPECT_LT((out.tau.segment<7>(7 * a) - tau).cwiseAbs().maxCoeff(), 1e-7 * (1 + tau.norm())) << k << " arm " << a;
      EXPECT_LT((out.D[a] - D).norm(), 1e-8 * D.norm()) << k;
      // The null-space torque does not reach the tool: J M^-1 N M = 0 (dynamic consistency).
      EXPECT_LT((d.J * Mi * N * d.M).norm(), 1e-6 * (1 + d.J.norm())) << k;
    }
    EXPECT_EQ(out.qp_status, -1);
  }
}

// Independent checks of one solved QP tick against the limits it was built with.
struct LimitCheck {
  double worst = -1e9;  // largest violation (positive = violated), in units of `scale`
  int near = 0;         // constraints within 1 % of `scale` of their bound (the check bites)
  void add(double value, double bound, double scale) {
    double v = (value - bound) / scale;
    worst = std::max(worst, v);
    if (v > -0.01) ++near;
  }
};

void check_limits(const DualArmModel& model, const ControlInput& in, const Eigen::VectorXd& qdd, const QpControllerConfig& cfg,
                  LimitCheck* joints, LimitCheck* torque, LimitCheck* distance) {
  std::array<ArmDynamics, 2> dyn;
  model.compute(in.q, in.qd, in.finger_width, &dyn);
  const double h = cfg.limit_horizon, dt = cfg.dt;
  Eigen::Vector3d sep = Eigen::Vector3d::Zero();
  for (int a = 0; a < 2; ++a) {
    const ArmLimits& l = model.arm(a).limits();
    const ArmDynamics& d = dyn[a];
    Vector7d q = in.q.segment<7>(7 * a), qd = in.qd.segment<7>(7 * a), a7 = qdd.segment<7>(7 * a);
    Vector7d tau = d.M * a7 + d.h;
    for (int j = 0; j < 7; ++j) {
      double qh = q[j] + qd[j] * h + 0.5 * a7[j] * h * h;
      joints->add(qh, l.q_max[j], 1.0);  // rad
      joints->add(-qh, -l.q_min[j], 1.0);
      joints->add(std::abs(qd[j] + a7[j] * dt), l.qd_max[j], l.qd_max[j]);
      torque->add(std::abs(tau[j]), l.tau_max[j], l.tau_max[j]);
    }
    Eigen::Vector3d p = d.tool.translation() + h * d.J.topRows<3>() * qd + 0.5 * h * h * d.J.topRows<3>() * a7;
    sep += a == 0 ? p : Eigen::Vector3d(-p);
  }
  if (in.ref.grasped) {
    double w = (in.ref.ee[0].pose.p - in.ref.ee[1].pose.p).norm() + cfg.distance_tol;
    distance->add(sep.norm(), w, 1.0);  // m
  }
}

TEST(ControlLaws, EverySolvedQpOfAStiffFiveKgEpisodeMeetsItsLimits) {
  EpisodeRunner runner;
  EpisodeConfig c;
  c.task = make_task("stool", 5.0, 4);
  ControlInput last;
  LimitCheck joints, torque, distance;
  int solved = 0;
  c.input_hook = [&](ControlInput& in) { last = in; };
  c.on_controller = [&](TaskController& ctl) {
    auto& qp = static_cast<QpController&>(ctl.law());
    if (qp.last_fallback_level() != 0) return;
    ++solved;
    check_limits(runner.model(), last, qp.last_qdd(), QpControllerConfig{}, &joints, &torque, &distance);
  };
  Vector6d K;
  K << 12800, 12800, 12800, 1280, 1280, 1280;
  FixedStiffness stiff(K);
  EpisodeResult r = runner.run(c, stiff);
  std::printf("%d solved ticks: worst scaled violation joints %.2e, torque %.2e, distance %.2e; near a bound: %d, %d, %d\n",
              solved, joints.worst, torque.worst, distance.worst, joints.near, torque.near, distance.near);
  EXPECT_GT(solved, 9000);
  EXPECT_LT(joints.worst, 1e-7);
  EXPECT_LT(torque.worst, 1e-7);
  EXPECT_LT(distance.worst, QpController::kDistanceSlack + 1e-12);
  EXPECT_FALSE(r.metrics.dropped());
  // This carry keeps well inside every limit (near-bound counts are printed); the random states
  // below are where the rows bite.
}

// Built to reach the limits: the stiffest K of the policy's bins (100000 N/m, 10000 Nm/rad), 5 kg,
// every stage of the plan in two thirds of its time (tools/hurried_limits runs more goals).
// The paper's rows run with the paper's per-hand impedance task (the paper's controller as
// printed); the braking bounds with the task asked for (cooperative unless asked otherwise).
LimitReport run_hurried(const std::string& object, int seed, JointLimitRows rows,
                        TaskSpace task = TaskSpace::kCooperative, const std::string& models = default_models_dir()) {
  EpisodeRunner runner(models);
  EpisodeConfig c;
  Workspace ws(models);  // the goal as these models' grasps draw it
  c.task = make_task(ws, load_workspace(models + "/workspace.txt").at(object), object, 5.0, seed);
  c.controller.qp.limit_rows = rows;
  c.controller.qp.task_space = rows == JointLimitRows::kPaper ? TaskSpace::kPerHand : task;
  hurry(&c.timing, 1.5);
  LimitProbe probe(runner.model(), &c);
  Vector6d K;
  K << 100000, 100000, 100000, 10000, 10000, 10000;
  FixedStiffness stiff(K);
  const LimitReport& out = probe.finish(runner.run(c, stiff));
  std::printf("%s seed %d, %s rows: %lld ticks, %d full QPs, box rows active on %d, torque rows on %d; worst: q %.2e rad "
              "past a limit, qd %.2e, tau %.2e of theirs%s\n",
              object.c_str(), seed, rows == JointLimitRows::kBraking ? "braking" : "paper", (long long)out.ticks,
              out.full_qp, out.box_active, out.torque_active, out.worst_q, out.worst_qd, out.worst_tau,
              out.dropped ? "; dropped" : "");
  return out;
}

// The braking bounds hold every limit in closed loop where the paper's rows do not
// (docs/controller.md, "A plan faster than the arms can follow"). The stockpot's goal, with the
// right-hand grasp it had before its half turn, drives the right wrist onto its position limit
// at its velocity limit (today's grasp keeps every joint 0.2 rad or more inside); the monitor's
// holds the torque limit.
TEST(ControlLaws, InClosedLoopAHurriedStiffFiveKgCarryStaysWithinTheLimitsTheQpHolds) {
  const OldStockpotGraspModels old;
  const LimitReport pot = run_hurried("stockpot", 1, JointLimitRows::kBraking, TaskSpace::kCooperative, old.dir());
  EXPECT_GE(pot.full_qp, pot.ticks);  // every tick solved the full QP: no rung dropped a row
  EXPECT_LT(pot.worst_q, 1e-6);
  // It did reach the position limit's margin (the braking bounds stop that far inside).
  EXPECT_GT(pot.worst_q, -QpControllerConfig{}.position_margin - 1e-4);
  EXPECT_LT(pot.worst_qd, 1e-6);
  EXPECT_LE(pot.worst_tau, 1e-9);
  EXPECT_GT(pot.box_active, 1000);
  EXPECT_FALSE(pot.dropped);
  // The per-hand task drives the monitor onto a torque limit (the cooperative one stays 0.22 Nm
  // short of it): the torque rows hold it there.
  const LimitReport mon = run_hurried("monitor", 4, JointLimitRows::kBraking, TaskSpace::kPerHand);
  EXPECT_LT(mon.worst_q, 1e-6);
  EXPECT_LT(mon.worst_qd, 1e-6);
  EXPECT_LE(mon.worst_tau, 1e-9);
  EXPECT_GT(mon.worst_tau, -1e-6);  // it did reach the torque limit
  EXPECT_GT(mon.torque_active, 100);
  EXPECT_GT(mon.box_active, 500);  // 883 measured (the approach aims at the grasp posture)
  const LimitReport coop = run_hurried("monitor", 4, JointLimitRows::kBraking);
  EXPECT_LT(coop.worst_q, 1e-6);
  EXPECT_LT(coop.worst_qd, 1e-6);
  EXPECT_LE(coop.worst_tau, 1e-9);
  EXPECT_FALSE(coop.dropped);
}

// The same episodes with the paper's rows (the braking bounds taken out): the limits go.
TEST(ControlLaws, InClosedLoopThePaperRowsLoseTheLimitsOnAHurriedStiffCarry) {
  const OldStockpotGraspModels old;
  const LimitReport pot = run_hurried("stockpot", 1, JointLimitRows::kPaper, TaskSpace::kCooperative, old.dir());
  EXPECT_GT(pot.worst_q, 0.1);  // measured 0.47 rad past a limit, 30x a velocity limit
  EXPECT_GT(pot.worst_qd, 1.0);
  EXPECT_LT(pot.full_qp, pot.ticks / 2);
  const LimitReport mon = run_hurried("monitor", 4, JointLimitRows::kPaper);
  EXPECT_GT(mon.worst_qd, 0.01);  // measured 5 % over a velocity limit
}

TEST(ControlLaws, RandomQpSolutionsMeetTheirLimitsAndTheLimitsBite) {
  DualArmModel model;
  QpControllerConfig cfg;
  cfg.limit_rows = JointLimitRows::kPaper;  // the rows check_limits recomputes (the braking bounds
                                            // lie inside them: test_braking_bound)
  QpController ctl(model, std::make_unique<DualActiveSetSolver>(), cfg);
  std::mt19937 rng(17);
  LimitCheck joints, torque, distance;
  int solved = 0, exceeded = 0;
  for (int k = 0; k < 600; ++k) {
    ControlInput in = random_control_input(model, rng, k % 3 == 0 ? 1.0 : 0.5);
    in.ref.grasped = k % 2 == 0;
    ctl.set_posture(in.q);
    ControlOutput out;
    ctl.compute(in, &out);
    if (out.qp_status == kQpDistanceExceeded) ++exceeded;
    if (out.qp_status != kQpSolved) continue;
    ++solved;
    check_limits(model, in, ctl.last_qdd(), cfg, &joints, &torque, &distance);
  }
  std::printf("%d of 600 solved (%d with the distance exceeded); worst scaled violation joints %.2e, torque %.2e, "
              "distance %.2e; near a bound: %d, %d, %d\n",
              solved, exceeded, joints.worst, torque.worst, distance.worst, joints.near, torque.near, distance.near);
  EXPECT_GT(solved, 300);
  EXPECT_LT(joints.worst, 1e-7);
  EXPECT_LT(torque.worst, 1e-7);
  EXPECT_LT(distance.worst, QpController::kDistanceSlack + 1e-12);
  // The rows act in these problems: a sign error in any of them would show as a violation.
  EXPECT_GT(joints.near, 50);
  EXPECT_GT(torque.near, 50);
  EXPECT_GT(distance.near, 10);
  // Right cuts meet the distance on most grasped ticks (23 of 300 exceed it after the cuts, at
  // these speeds); a wrong-signed cut leaves it to the final check far more often (~140).
  EXPECT_LT(exceeded, 60);
}

// Delegates to the real solver but answers "infeasible" to the calls listed in `fail`, and
// records the row count of every call.
class FailingSolver : public QpSolver {
 public:
  explicit FailingSolver(std::vector<int> fail) : fail_(std::move(fail)) {}
  const char* name() const override { return "failing on purpose"; }
  QpStatus solve(const QpProblem& p, QpResult* r) override {
    int call = int(rows.size());
    rows.push_back(p.m());
    QpStatus s = real_.solve(p, r);
    if (std::find(fail_.begin(), fail_.end(), call) != fail_.end()) return r->status = QpStatus::kInfeasible;
    return s;
  }
  std::vector<int> rows;

 private:
  std::vector<int> fail_;
  DualActiveSetSolver real_;
};

TEST(ControlLaws, EachRungOfTheFallbackLadder) {
  DualArmModel model;
  std::mt19937 rng(3);
  ControlInput in = random_control_input(model, rng);
  in.ref.grasped = true;
  const int full = 56 + QpController::kMaxCuts;
  // Rung n is reached when the full QP and the n - 1 rungs before it fail. The paper's rows drop
  // the joint rows on rung 2 (28 torque rows left); the braking rows soften them instead (all 56
  // rows, each joint row with its slack).
  for (JointLimitRows kind : {JointLimitRows::kPaper, JointLimitRows::kBraking}) {
    const int second = kind == JointLimitRows::kPaper ? 28 : 56;
    const std::vector<std::vector<int>> expect_rows{{full, 56}, {full, 56, second}, {full, 56, second, 0}};
    QpControllerConfig cfg;
    cfg.limit_rows = kind;
    for (int rung = 1; rung <= 3; ++rung) {
      std::vector<int> fail;
      for (int c = 0; c < rung; ++c) fail.push_back(c);
      auto solver = std::make_unique<FailingSolver>(fail);
      FailingSolver* s = solver.get();
      QpController ctl(model, std::move(solver), cfg);
      ctl.set_posture(in.q);
      ControlOutput out;
      ctl.compute(in, &out);
      EXPECT_EQ(ctl.last_fallback_level(), rung);
      EXPECT_EQ(out.qp_status, kQpInfeasible);
      EXPECT_EQ(s->rows, expect_rows[rung - 1]) << "rung " << rung << (kind == JointLimitRows::kPaper ? " paper" : " braking");
    }
  }
  // Everything fails: the command is h alone (zero acceleration), still reported infeasible.
  auto solver = std::make_unique<FailingSolver>(std::vector<int>{0, 1, 2, 3});
  QpController ctl(model, std::move(solver));
  ctl.set_posture(in.q);
  ControlOutput out;
  ctl.compute(in, &out);
  std::array<ArmDynamics, 2> dyn;
  model.compute(in.q, in.qd, in.finger_width, &dyn);
  EXPECT_LT((out.tau.head<7>() - dyn[0].h).norm(), 1e-9);
  EXPECT_EQ(out.qp_status, kQpInfeasible);
}

// With the braking rows, a joint that can no longer stop in time is asked to brake at the
// deceleration the bounds count on, not at kBrakingSearch: its box stays non-empty, the full QP
// solves, and the joint brakes hard. (Before that floor its box was empty, lo > hi, and only the
// softened rung held it; asking for kBrakingSearch there chased the joint through the others at
// their torque limits: the next test but one.)
TEST(ControlLaws, TheBrakingRowsAskAJointThatCannotStopInTimeForItsCapacityAndTheFullQpSolves) {
  DualArmModel model;
  std::mt19937 rng(3);
  ControlInput in = random_control_input(model, rng, 0.3);
  in.ref.grasped = false;
  const ArmLimits& lim = model.arm(0).limits();
  in.q[3] = lim.q_max[3] - 0.01;  // joint 4, 1 cm short of its limit at 90 % of its speed
  in.qd[3] = 0.9 * lim.qd_max[3];
  QpControllerConfig cfg;
  cfg.limit_rows = JointLimitRows::kBraking;
  QpController ctl(model, std::make_unique<DualActiveSetSolver>(), cfg);
  ctl.set_posture(in.q);
  ControlOutput out;
  ctl.compute(in, &out);
  EXPECT_EQ(ctl.last_fallback_level(), 0);
  EXPECT_EQ(out.qp_status, kQpSolved);
  EXPECT_LT(ctl.last_qdd()[3], 0.0);
  EXPECT_LT(out.tau[3], -0.5 * lim.tau_max[3]);  // braking hard (measured -61.9 of -87 Nm)
  for (int i = 0; i < 14; ++i) EXPECT_LE(std::abs(out.tau[i]), model.arm(i / 7).limits().tau_max[i % 7] * (1 + 1e-9));
}

// A joint knocked past its speed limit in one tick (the hurried stockpot: a contact took the right
// arm's joint 6 from 2.61 to 2.80 rad/s): its bound falls faster than the driver's torque rate
// lets the acceleration follow. The rows ask for the fastest fall the rate allows, so the tick
// still solves the full QP, within the rate rows, and the joint brakes.
TEST(ControlLaws, AJointKnockedPastItsSpeedLimitBrakesAsFastAsTheTorqueRateLetsItWithTheFullQp) {
  DualArmModel model;
  std::mt19937 rng(11);
  ControlInput in = random_control_input(model, rng, 0.3);
  in.ref.grasped = false;
  QpControllerConfig cfg;
  QpController ctl(model, std::make_unique<DualActiveSetSolver>(), cfg);
  ctl.set_posture(in.q);
  ControlOutput out;
  ctl.compute(in, &out);  // a first tick: the torque the rate rows count from
  ASSERT_EQ(out.qp_status, kQpSolved);
  const int i = 12;  // the right arm's joint 6
  const double qd_max = model.arm(1).limits().qd_max[5];
  in.tau_prev = out.tau;
  in.has_tau_prev = true;
  in.qd[i] = 1.07 * qd_max;
  std::array<ArmDynamics, 2> dyn;
  model.compute(in.q, in.qd, in.finger_width, &dyn);
  const Vector7d a_now = dyn[1].M.inverse() * (in.tau_prev.segment<7>(7) - dyn[1].h);
  ctl.compute(in, &out);
  const double step = cfg.torque_rate_max * cfg.dt;
  std::printf("qdd %.2f from %.2f; largest torque step %.3f Nm\n", ctl.last_qdd()[i], a_now[5],
              (out.tau - in.tau_prev).cwiseAbs().maxCoeff());
  EXPECT_EQ(ctl.last_fallback_level(), 0);
  EXPECT_EQ(out.qp_status, kQpSolved);
  EXPECT_LE((out.tau - in.tau_prev).cwiseAbs().maxCoeff(), step + 1e-9);
  EXPECT_LT(ctl.last_qdd()[i], a_now[5] - 0.5 * step / dyn[1].M(5, 5));  // it does brake, at about the rate
}

// Landscape goal 102, the 0.5 kg monitor, 12800 N/m, ideal: at the end of the carry the object
// pushes the right wrist 1 mrad past its limit. With the softened rung asking that joint for
// kBrakingSearch the arms went to 87 Nm and dropped it; asked for its braking capacity, the
// monitor is placed (docs/controller.md, "A joint limit at the end of a carry").
TEST(ControlLaws, InClosedLoopAWristPushedPastItsLimitBrakesAtItsCapacityAndThePlaceHolds) {
  EpisodeRunner runner;
  FixedStiffness K(parse_stiffness("12800,12800,12800,1280,1280,1280"));
  EpisodeConfig c;
  c.task = make_task("monitor", 0.5, 102);
  const EpisodeResult r = runner.run(c, K);
  std::printf("monitor 0.5 kg, goal 102, 12800 N/m: tracking %.4f m, %lld infeasible ticks, %.1f N, %.1f Nm\n",
              r.metrics.tracking_error(), (long long)r.metrics.infeasible_ticks(), r.metrics.max_internal_force(),
              r.metrics.max_abs_torque());
  EXPECT_FALSE(r.metrics.dropped());
  EXPECT_TRUE(r.metrics.success());
  EXPECT_LT(r.metrics.infeasible_ticks(), 50);  // 6 measured; 269 before
  EXPECT_LT(r.metrics.max_internal_force(), 70.0);  // 46.9 N; 110 before
  EXPECT_LT(r.metrics.tracking_error(), 0.003);  // 0.0014 m
}

TEST(ControlLaws, CuttingPlanesAreKeptCheckedAndTheLastFeasibleCutSurvivesAFailure) {
  DualArmModel model;
  QpControllerConfig cfg;
  std::mt19937 rng(23);
  int recut = 0, kept = 0;
  for (int k = 0; k < 400 && kept < 5; ++k) {
    ControlInput in = random_control_input(model, rng, 1.0);
    in.ref.grasped = true;
    QpController ctl(model, std::make_unique<DualActiveSetSolver>(), cfg);
    ctl.set_posture(in.q);
    ControlOutput out;
    ctl.compute(in, &out);
    if (ctl.last_fallback_level() != 0 || ctl.last_cuts() < 2) continue;
    ++recut;
    // Every cut so far is still in the problem, and the answer is judged by the true distance.
    const QpProblem& p = ctl.last_problem();
    for (int c = 0; c < ctl.last_cuts(); ++c) EXPECT_GT(p.A.row(56 + c).norm(), 0) << "cut " << c;
    LimitCheck j, t, d;
    check_limits(model, in, ctl.last_qdd(), cfg, &j, &t, &d);
    if (out.qp_status == kQpSolved) EXPECT_LT(d.worst, QpController::kDistanceSlack + 1e-12);
    else EXPECT_EQ(out.qp_status, kQpDistanceExceeded);
    // The same tick with the first re-cut failing keeps the first cut's solution.
    auto failing = std::make_unique<FailingSolver>(std::vector<int>{1});
    QpController broken(model, std::move(failing), cfg);
    broken.set_posture(in.q);
    ControlOutput o2;
    broken.compute(in, &o2);
    EXPECT_EQ(broken.last_fallback_level(), 0);
    EXPECT_EQ(o2.qp_status, kQpDistanceExceeded);
    DualActiveSetSolver plain;
    QpResult r1;
    QpProblem one = broken.last_problem();
    for (int c = 1; c < QpController::kMaxCuts; ++c) one.A.row(56 + c).setZero(), one.b[56 + c] = -1;
    ASSERT_EQ(plain.solve(one, &r1), QpStatus::kSolved);
    EXPECT_LT((broken.last_qdd() - r1.x).norm(), 1e-9 * (1 + r1.x.norm()));
    ++kept;
  }
  std::printf("%d ticks re-cut, %d checked with a failing re-cut\n", recut, kept);
  EXPECT_GE(recut, 5);
  EXPECT_GE(kept, 5);
}

}  // namespace
}  // namespace davil
