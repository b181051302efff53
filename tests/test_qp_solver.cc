// The fast QP backend against the NLopt SLSQP reference on problems of the controller's own
// shape (built by QpController from random states, references and stiffnesses): the same
// optimum within 1e-6, or both infeasible; and the KKT conditions hold at the fast solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "controller/dual_active_set_solver.h"
#include "controller/qp_controller.h"
#include "controller/slsqp_solver.h"
#include "tests/random_control_input.h"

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
  std::uniform_real_distribution<double> u(-1, 1);
  int both_solved = 0, both_infeasible = 0, disagree = 0, active_rows = 0;
  double worst_dx = 0, worst_kkt = 0;
  const int kProblems = 1000;
  for (int k = 0; k < kProblems; ++k) {
    bool wild = k % 10 == 0;  // some states beyond the velocity limits: often infeasible
    ControlInput in = random_control_input(model, rng, wild ? 1.5 : 0.8, 0.02, 150);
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

// Certified adversarial problems: built from a known KKT point (x*, lambda* >= 0), so x* is the
// unique optimum, or around a Farkas certificate (y >= 0, A'y = 0, b'y > 0), so no x is
// feasible. Ill-conditioned H (to 1e10), degenerate vertices (active rows with zero multiplier,
// more rows through x* than unknowns), equality pairs (a'x >= b and -a'x >= -b), and scales of
// H, A, b and x from 1e-6 to 1e6.
struct Certified {
  QpProblem p;
  Eigen::VectorXd x;
  bool feasible = true;
};

Certified make_certified(std::mt19937& rng, bool feasible) {
  std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
  auto pow10 = [&](double lo, double hi) { return std::pow(10.0, lo + (hi - lo) * u01(rng)); };
  const int n = 2 + int(u01(rng) * 13);  // 2..14
  Certified c;
  c.feasible = feasible;
  Eigen::MatrixXd Q = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(rng); }).householderQr().householderQ();
  double cond = pow10(0, 10), sh = pow10(-6, 6), sa = pow10(-6, 6), sx = pow10(-6, 6);
  Eigen::VectorXd sig(n);
  for (int i = 0; i < n; ++i) sig[i] = std::pow(cond, n > 1 ? double(i) / (n - 1) : 0.0);
  Eigen::MatrixXd H = sh * Q * sig.asDiagonal() * Q.transpose();
  H = 0.5 * (H + H.transpose()).eval();
  Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(n, [&] { return sx * u(rng); });
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> b, lambda;
  auto row = [&] { return Eigen::VectorXd(Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); }) * sa * pow10(-1, 1)); };
  if (feasible) {
    int k = int(u01(rng) * n);  // independent active rows
    Eigen::VectorXd g = -H * x;
    for (int i = 0; i < k; ++i) {
      Eigen::VectorXd a = row();
      double l = u01(rng) < 0.25 ? 0.0 : sh * sx * sa * pow10(-1, 1);  // zero: weakly active
      rows.push_back(a), b.push_back(a.dot(x)), lambda.push_back(l);
      g += l * a;
      if (u01(rng) < 0.3) rows.push_back(-a), b.push_back(-a.dot(x)), lambda.push_back(0.0);  // equality pair
    }
    // Degenerate vertex: extra rows through x* that are combinations of the active ones.
    if (k >= 2 && u01(rng) < 0.3) {
      Eigen::VectorXd a = u01(rng) * rows[0] + u01(rng) * rows[1];
      rows.push_back(a), b.push_back(a.dot(x)), lambda.push_back(0.0);
    }
    int inactive = int(u01(rng) * 3 * n);
    for (int i = 0; i < inactive; ++i) {
      Eigen::VectorXd a = row();
      rows.push_back(a), b.push_back(a.dot(x) - a.norm() * (sx + 1e-300) * pow10(-2, 0)), lambda.push_back(0.0);
    }
    c.p.resize(n, int(rows.size()));
    c.p.H = H;
    c.p.g = g;
  } else {
    int k = 1 + int(u01(rng) * n);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < k; ++i) {
      Eigen::VectorXd a = row();
      double ci = pow10(-1, 1);
      sum += ci * a;
      rows.push_back(a), b.push_back(a.dot(x));
    }
    Eigen::VectorXd a = -sum;  // y = (c, 1): A'y = 0
    double gap = (a.norm() * sx + 1e-300) * pow10(-3, 0);  // b'y = gap > 0
    rows.push_back(a), b.push_back(a.dot(x) + gap);
    c.p.resize(n, int(rows.size()));
    c.p.H = H;
    c.p.g = Eigen::VectorXd::NullaryExpr(n, [&] { return sh * sx * u(rng); });
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    c.p.A.row(int(i)) = rows[i].transpose();
    c.p.b[int(i)] = b[i];
  }
  c.x = x;
  return c;
}

TEST(QpSolver, ScaleInvariantOnOneRow) {
  // H = [1e12], A = [1], b = [1]: x = 1 (absolute tolerances used to call this infeasible).
  QpProblem p;
  p.resize(1, 1);
  p.H(0, 0) = 1e12;
  p.A(0, 0) = 1;
  p.b[0] = 1;
  DualActiveSetSolver s;
  QpResult r;
  ASSERT_EQ(s.solve(p, &r), QpStatus::kSolved);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.lambda[0], 1e12, 1e0);
}

TEST(QpSolver, CertifiedAdversarialSuite) {
  const char* seed = std::getenv("DAVIL_QP_SUITE_SEED");  // other draws: DAVIL_QP_SUITE_SEED=N
  std::mt19937 rng(seed ? unsigned(std::atoi(seed)) : 2024u);
  DualActiveSetSolver s;
  int feasible = 0, infeasible = 0, false_infeasible = 0, false_solved = 0;
  double worst_violation = 0, worst_objective = 0;
  for (int k = 0; k < 4000; ++k) {
    Certified c = make_certified(rng, k % 4 != 3);
    QpResult r;
    QpStatus st = s.solve(c.p, &r);
    if (!c.feasible) {
      ++infeasible;
      if (st == QpStatus::kSolved) {
        ++false_solved;
        ADD_FAILURE() << "problem " << k << " has a Farkas certificate but came back solved";
      }
      continue;
    }
    ++feasible;
    if (st != QpStatus::kSolved) {
      ++false_infeasible;
      if (false_infeasible < 5) {
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e(c.p.H);
        ADD_FAILURE() << "problem " << k << " (n " << c.p.n() << ", m " << c.p.m() << ", cond(H) "
                      << e.eigenvalues().maxCoeff() / e.eigenvalues().minCoeff() << "): " << to_string(st);
      }
      continue;
    }
    double xmax = std::max(r.x.cwiseAbs().maxCoeff(), c.x.cwiseAbs().maxCoeff());
    for (int i = 0; i < c.p.m(); ++i) {
      double scale = c.p.A.row(i).norm() * xmax + std::abs(c.p.b[i]) + 1e-300;
      worst_violation = std::max(worst_violation, (c.p.b[i] - c.p.A.row(i).dot(r.x)) / scale);
    }
    auto f = [&](const Eigen::VectorXd& x) { return 0.5 * x.dot(c.p.H * x) + c.p.g.dot(x); };
    double fs = f(c.x), fr = f(r.x);
    double fscale = std::abs(fs) + 0.5 * std::abs(c.x.dot(c.p.H * c.x)) + std::abs(c.p.g.dot(c.x)) + 1e-300;
    worst_objective = std::max(worst_objective, std::abs(fr - fs) / fscale);
  }
  std::printf("%d feasible (%d called infeasible), %d infeasible (%d called solved); worst relative row violation "
              "%.2e, worst relative objective gap %.2e\n",
              feasible, false_infeasible, infeasible, false_solved, worst_violation, worst_objective);
  EXPECT_EQ(false_infeasible, 0);
  EXPECT_EQ(false_solved, 0);
  EXPECT_LT(worst_violation, 1e-9);
  EXPECT_LT(worst_objective, 1e-6);
}

}  // namespace
}  // namespace davil
