#include "controller/slsqp_solver.h"

#include <nlopt.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace davil {

namespace {
struct Data {
  const QpProblem* p;  // rows normalised, objective scaled: SLSQP's tolerances are absolute
  double f_scale = 1;
  int evaluations = 0;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  Data* d = static_cast<Data*>(data);
  ++d->evaluations;
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::VectorXd hx = d->p->H * xv;
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = d->f_scale * (hx + d->p->g);
  return d->f_scale * (0.5 * xv.dot(hx) + d->p->g.dot(xv));
}

// NLopt wants c(x) <= 0: c = b - A x.
void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const QpProblem* p = static_cast<Data*>(data)->p;
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::Map<Eigen::VectorXd>(result, m) = p->b - p->A * xv;
  if (grad)
    for (unsigned i = 0; i < m; ++i)
      for (unsigned j = 0; j < n; ++j) grad[i * n + j] = -p->A(i, j);
}
}  // namespace

QpStatus SlsqpSolver::solve(const QpProblem& p_in, QpResult* r) {
  const int n = p_in.n(), m = p_in.m();
  QpProblem p = p_in;
  Eigen::VectorXd row_scale(m);
  for (int i = 0; i < m; ++i) {
    row_scale[i] = std::max(p.A.row(i).norm(), 1e-300);
    p.A.row(i) /= row_scale[i];
    p.b[i] /= row_scale[i];
  }
  Data data{&p, 1.0 / std::max(1.0, p.H.cwiseAbs().maxCoeff())};
  nlopt::opt opt(nlopt::LD_SLSQP, unsigned(n));
  opt.set_min_objective(objective, &data);
  if (m > 0) opt.add_inequality_mconstraint(constraints, &data, std::vector<double>(m, tol_));
  // SLSQP stops on a small step (XTOL_REACHED) with constraints still violated by ~1e-5; a
  // step tolerance of zero and restarts from its own answer get it to the vertex.
  opt.set_xtol_rel(0.0);
  opt.set_ftol_rel(tol_ * 1e-3);
  opt.set_maxeval(max_eval_);
  // Start from the unconstrained minimum: from x = 0 SLSQP's line search often stalls at once
  // on this problem's scale (accelerations of 1e2..1e3 rad/s^2).
  Eigen::VectorXd x0 = -p.H.llt().solve(p.g);
  std::vector<double> x(x0.data(), x0.data() + n);
  double f = 0;
  nlopt::result res = nlopt::FAILURE;
  for (int attempt = 0; attempt < 4; ++attempt) {
    try {
      res = opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      res = nlopt::ROUNDOFF_LIMITED;  // often at the optimum already: judged by feasibility below
    } catch (const std::exception&) {
      r->status = QpStatus::kError;
      return r->status;
    }
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    double viol = m > 0 ? (p.b - p.A * xv).maxCoeff() : 0.0;
    if (viol <= 1e-9 * (1.0 + xv.cwiseAbs().maxCoeff())) break;
  }
  r->x = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  r->objective = 0.5 * r->x.dot(p.H * r->x) + p.g.dot(r->x);
  r->iterations = data.evaluations;
  // Polish on SLSQP's active set (rows of the normalised problem).
  r->lambda.setZero(m);
  double scale = 1.0 + r->x.cwiseAbs().maxCoeff();
  std::vector<char> act(m, 0);
  Eigen::VectorXd slack = p.A * r->x - p.b;
  for (int i = 0; i < m; ++i) act[i] = slack[i] < 1e-6 * scale;
  // Primal active set (Nocedal & Wright, Algorithm 16.3) from SLSQP's (nearly feasible) point:
  // step to the optimum on the working set, blocked by the first inactive row it would violate.
  bool polished = false;
  Eigen::VectorXd xw = r->x, lam(m);
  {
    for (int iter = 0; iter < 10 * (n + m) && !polished; ++iter) {
      std::vector<int> rows;
      for (int i = 0; i < m; ++i)
        if (act[i]) rows.push_back(i);
      const int k = int(rows.size());
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
      Eigen::VectorXd rhs(n + k);
      K.topLeftCorner(n, n) = p.H;
      rhs.head(n) = -(p.H * xw + p.g);  // step d: H d + (Hx + g) = N' lambda, N (x + d) = b_N
      for (int j = 0; j < k; ++j) {
        K.block(0, n + j, n, 1) = -p.A.row(rows[j]).transpose();
        K.block(n + j, 0, 1, n) = p.A.row(rows[j]);
        rhs[n + j] = p.b[rows[j]] - p.A.row(rows[j]).dot(xw);  // also absorbs SLSQP's small violations
      }
      Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
      Eigen::VectorXd d = sol.head(n);
      if (d.norm() <= 1e-12 * scale) {
        int most_negative = -1;
        double neg = -1e-12;
        lam.setZero();
        for (int j = 0; j < k; ++j) {
          lam[rows[j]] = sol[n + j];
          if (sol[n + j] < neg) neg = sol[n + (most_negative = j)];
        }
        if (most_negative < 0) {
          polished = true;
          r->x = xw;
          for (int i = 0; i < m; ++i) r->lambda[i] = lam[i] / row_scale[i];
        } else {
          act[rows[most_negative]] = 0;
        }
        continue;
      }
      double alpha = 1.0;
      int block = -1;
      for (int i = 0; i < m; ++i) {
        double ad = p.A.row(i).dot(d);
        if (act[i] || ad >= -1e-14) continue;
        double step = (p.b[i] - p.A.row(i).dot(xw)) / ad;
        if (step < alpha) {
          alpha = std::max(step, 0.0);
          block = i;
        }
      }
      xw += alpha * d;
      if (block >= 0) act[block] = 1;
    }
  }
  r->objective = 0.5 * r->x.dot(p.H * r->x) + p.g.dot(r->x);
  slack = p.A * r->x - p.b;
  double worst = m > 0 ? -slack.minCoeff() : 0.0;
  if (res == nlopt::MAXEVAL_REACHED) return r->status = QpStatus::kMaxIterations;
  // SLSQP may claim success on an infeasible point: check.
  if (worst > 1e-6 * scale) return r->status = QpStatus::kInfeasible;
  return r->status = res > 0 || res == nlopt::ROUNDOFF_LIMITED ? QpStatus::kSolved : QpStatus::kError;
}

}  // namespace davil
