// The fast QP backend against the NLopt SLSQP reference on problems of the controller's own
// shape (built by QpController from random states, references and stiffnesses): the same
// optimum within 1e-6, or both infeasible; and the KKT conditions hold at the fast solution.
#include <gtest/gtest.h>

#include <random>

#include "controller/dual_active_set_solver.h"
#include "controller/qp_controller.h"
#include "controller/slsqp_solver.h"

namespace davil {
namespace {

TEST(QpSolver, SmallProblemWithKnownAnswer) {
  // min (x0-1)^2 + (x1-2)^2  s.t. x0 + x1 <= 2, x0 >= 0  ->  x = (0.5, 1.5)
  QpProblem p;
  p.resize(2, 2);
  p.H = 2 * Eigen::Matrix2d::Identity();
  p.g << -2, -4;
  p.A << -1, -1, 1, 0;
  p.b << -2, 0;
  DualActiveSetSolver s;
  QpResult r;
  ASSERT_EQ(s.solve(p, &r), QpStatus::kSolved);
  EXPECT_NEAR(r.x[0], 0.5, 1e-12);
  EXPECT_NEAR(r.x[1], 1.5, 1e-12);
  EXPECT_NEAR(r.lambda[0], 1.0, 1e-12);
  EXPECT_NEAR(r.lambda[1], 0.0, 1e-12);
  // Contradictory constraints: x0 >= 1 and x0 <= 0.
  p.A << 1, 0, -1, 0;
  p.b << 1, 0;
  EXPECT_EQ(s.solve(p, &r), QpStatus::kInfeasible);
}

TEST(QpSolver, DualActiveSetMatchesSlsqpOnControllerProblems) {
  DualArmModel model;
  QpController ctl(model, std::make_unique<DualActiveSetSolver>());
  DualActiveSetSolver fast;
  SlsqpSolver reference;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u01(0, 1), u(-1, 1);
  int both_solved = 0, both_infeasible = 0, disagree = 0, active_rows = 0;
  double worst_dx = 0, worst_kkt = 0;
  const int kProblems = 1000;
  for (int k = 0; k < kProblems; ++k) {
    ControlInput in;
    bool wild = k % 10 == 0;  // some states beyond the velocity limits: often infeasible
    for (int a = 0; a < 2; ++a) {
      const ArmLimits& l = model.arm(a).limits();
      for (int j = 0; j < 7; ++j) {
        double span = l.q_max[j] - l.q_min[j];
        in.q[7 * a + j] = l.q_min[j] + (0.02 + 0.96 * u01(rng)) * span;
        in.qd[7 * a + j] = (wild ? 1.5 : 0.8) * l.qd_max[j] * u(rng);
      }
      in.finger_width[a] = 0.08 * u01(rng);
    }
    std::array<ArmDynamics, 2> dyn;
    model.compute(in.q, in.qd, in.finger_width, &dyn);
    for (int a = 0; a < 2; ++a) {
      Pose x = Pose::from(dyn[a].tool);
      in.ref.ee[a].pose.p = x.p + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      in.ref.ee[a].pose.q = (x.q * Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitX()))).normalized();
      for (int i = 0; i < 6; ++i) {
        in.ref.ee[a].twist[i] = 0.2 * u(rng);
        in.K[a][i] = 20 * std::floor(1 + 150 * u01(rng));
      }
    }
    in.ref.grasped = k % 2 == 0;
    Vector14d posture = in.q;
    for (int i = 0; i < 14; ++i) posture[i] += 0.1 * u(rng);
    ctl.set_posture(posture);
    ControlOutput out;
    ctl.compute(in, &out);
    const QpProblem& p = ctl.last_problem();
    QpResult rf, rs;
    QpStatus sf = fast.solve(p, &rf), ss = reference.solve(p, &rs);
    if (sf == QpStatus::kSolved && ss == QpStatus::kSolved) {
      ++both_solved;
      double dx = (rf.x - rs.x).norm() / (1.0 + rs.x.norm());
      worst_dx = std::max(worst_dx, dx);
      KktError e = kkt_error(p, rf);
      worst_kkt = std::max(worst_kkt, e.max());
      active_rows += int((rf.lambda.array() > 0).count());
      if (dx > 1e-6) {
        ++disagree;
        if (disagree < 5)
          std::printf("problem %d: dx %.2e, f fast %.10g slsqp %.10g, kkt fast %.2e slsqp %.2e, primal viol slsqp %.2e\n", k, dx,
                      rf.objective, rs.objective, kkt_error(p, rf).max(), kkt_error(p, rs).max(), kkt_error(p, rs).primal);
      }
    } else if (sf == QpStatus::kInfeasible && ss == QpStatus::kInfeasible) {
      ++both_infeasible;
    } else {
      ++disagree;
      ADD_FAILURE() << "problem " << k << ": fast " << to_string(sf) << ", SLSQP " << to_string(ss);
    }
  }
  std::printf("%d both solved (%d active rows in all), %d both infeasible, worst |dx|/(1+|x|) %.2e, worst KKT %.2e\n",
              both_solved, active_rows, both_infeasible, worst_dx, worst_kkt);
  EXPECT_EQ(disagree, 0);
  EXPECT_LT(worst_dx, 1e-6);
  EXPECT_LT(worst_kkt, 1e-8);
  EXPECT_GT(both_solved, kProblems / 2);
  EXPECT_GT(both_infeasible, 0);
  EXPECT_GT(active_rows, both_solved / 10);  // constraints actually bite in these problems
}

}  // namespace
}  // namespace davil
