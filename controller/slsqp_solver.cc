#include "controller/slsqp_solver.h"

#include <nlopt.hpp>

#include <cmath>
#include <vector>

namespace davil {

namespace {
struct Data {
  const QpProblem* p;
  int evaluations = 0;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  Data* d = static_cast<Data*>(data);
  ++d->evaluations;
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::VectorXd hx = d->p->H * xv;
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = hx + d->p->g;
  return 0.5 * xv.dot(hx) + d->p->g.dot(xv);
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

QpStatus SlsqpSolver::solve(const QpProblem& p, QpResult* r) {
  const int n = p.n(), m = p.m();
  Data data{&p};
  nlopt::opt opt(nlopt::LD_SLSQP, unsigned(n));
  opt.set_min_objective(objective, &data);
  if (m > 0) opt.add_inequality_mconstraint(constraints, &data, std::vector<double>(m, tol_));
  opt.set_xtol_rel(tol_);
  opt.set_ftol_rel(tol_ * 1e-2);
  opt.set_maxeval(max_eval_);
  std::vector<double> x(n, 0.0);
  double f = 0;
  nlopt::result res;
  try {
    res = opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    res = nlopt::ROUNDOFF_LIMITED;  // often at the optimum already: judged by feasibility below
  } catch (const std::exception&) {
    r->status = QpStatus::kError;
    return r->status;
  }
  r->x = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  r->objective = 0.5 * r->x.dot(p.H * r->x) + p.g.dot(r->x);
  r->iterations = data.evaluations;
  // Multipliers from the active rows by least squares on the stationarity condition.
  r->lambda.setZero(m);
  Eigen::VectorXd slack = p.A * r->x - p.b;
  double worst = m > 0 ? -slack.minCoeff() : 0.0;
  double scale = 1.0 + r->x.cwiseAbs().maxCoeff();
  std::vector<int> act;
  for (int i = 0; i < m; ++i)
    if (slack[i] < 1e-7 * scale * (1.0 + p.A.row(i).norm())) act.push_back(i);
  if (!act.empty()) {
    Eigen::MatrixXd N(n, act.size());
    for (size_t k = 0; k < act.size(); ++k) N.col(k) = p.A.row(act[k]).transpose();
    Eigen::VectorXd l = N.colPivHouseholderQr().solve(p.H * r->x + p.g);
    for (size_t k = 0; k < act.size(); ++k) r->lambda[act[k]] = l[k];
  }
  if (res == nlopt::MAXEVAL_REACHED) return r->status = QpStatus::kMaxIterations;
  // SLSQP may claim success on an infeasible point: check.
  if (worst > 1e-6 * scale) return r->status = QpStatus::kInfeasible;
  return r->status = res > 0 || res == nlopt::ROUNDOFF_LIMITED ? QpStatus::kSolved : QpStatus::kError;
}

}  // namespace davil
