#include "controller/qp_solver.h"

#include <algorithm>

namespace davil {

const char* to_string(QpStatus s) {
  switch (s) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kMaxIterations: return "max iterations";
    case QpStatus::kError: return "error";
  }
  return "?";
}

double KktError::max() const { return std::max({stationarity, primal, dual, complementarity}); }

KktError kkt_error(const QpProblem& p, const QpResult& r) {
  KktError e;
  Eigen::VectorXd grad = p.H * r.x + p.g;
  Eigen::VectorXd stat = grad - p.A.transpose() * r.lambda;
  e.stationarity = stat.cwiseAbs().maxCoeff() / (1.0 + grad.cwiseAbs().maxCoeff());
  for (int i = 0; i < p.m(); ++i) {
    double scale = 1.0 + p.A.row(i).norm() * (1.0 + r.x.cwiseAbs().maxCoeff());
    double slack = (p.A.row(i).dot(r.x) - p.b[i]) / scale;
    e.primal = std::max(e.primal, -slack);
    e.dual = std::max(e.dual, -r.lambda[i]);
    // |lambda s| relative to the multiplier's size: a strongly active row may carry a large
    // multiplier, and what matters is that its slack is ~0.
    e.complementarity = std::max(e.complementarity, std::abs(r.lambda[i] * slack) / (1.0 + std::abs(r.lambda[i])));
  }
  return e;
}

}  // namespace davil
