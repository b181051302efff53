#include "controller/dual_active_set_solver.h"

#include <cmath>
#include <limits>

namespace davil {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-12;
}  // namespace

// Appends the constraint whose d = J' a_p is in d_: rotates d_ so that only its first iq+1
// entries are non-zero (applying the same rotations to J's columns), then stores it as R's
// next column. False if the new normal is (numerically) dependent on the active ones.
bool DualActiveSetSolver::add_constraint(int n) {
  for (int j = n - 1; j > iq_; --j) {
    double a = d_[j - 1], b = d_[j];
    if (b == 0.0) continue;
    double h = std::hypot(a, b), c = a / h, s = b / h;
    d_[j - 1] = h;
    d_[j] = 0.0;
    for (int k = 0; k < n; ++k) {
      double x = J_(k, j - 1), y = J_(k, j);
      J_(k, j - 1) = c * x + s * y;
      J_(k, j) = -s * x + c * y;
    }
  }
  if (std::abs(d_[iq_]) <= kEps * (1.0 + d_.head(iq_ + 1).norm())) return false;
  R_.col(iq_).head(iq_ + 1) = d_.head(iq_ + 1);
  ++iq_;
  return true;
}

// Removes the active constraint at `position`: shifts R's later columns left and restores
// its triangular form with Givens rotations on rows, mirrored on J's columns.
void DualActiveSetSolver::drop_constraint(int n, int position) {
  is_active_[active_[position]] = 0;
  for (int j = position; j + 1 < iq_; ++j) {
    active_[j] = active_[j + 1];
    u_[j] = u_[j + 1];
    R_.col(j).head(iq_) = R_.col(j + 1).head(iq_);
  }
  --iq_;
  R_.col(iq_).setZero();
  for (int j = position; j < iq_; ++j) {
    double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    double h = std::hypot(a, b), c = a / h, s = b / h;
    for (int k = j; k < iq_; ++k) {
      double x = R_(j, k), y = R_(j + 1, k);
      R_(j, k) = c * x + s * y;
      R_(j + 1, k) = -s * x + c * y;
    }
    R_(j + 1, j) = 0.0;
    for (int k = 0; k < n; ++k) {
      double x = J_(k, j), y = J_(k, j + 1);
      J_(k, j) = c * x + s * y;
      J_(k, j + 1) = -s * x + c * y;
    }
  }
}

QpStatus DualActiveSetSolver::solve(const QpProblem& p, QpResult* r) {
  const int n = p.n(), m = p.m();
  r->iterations = 0;
  r->x.resize(n);
  r->lambda.setZero(m);
  llt_.compute(p.H);
  if (llt_.info() != Eigen::Success) return r->status = QpStatus::kError;

  // J = L^-T, unconstrained minimum x = -H^-1 g.
  J_.setIdentity(n, n);
  llt_.matrixU().solveInPlace(J_);
  r->x = -llt_.solve(p.g);

  // Normalised rows: a_i' x >= b_i with |a_i| = 1.
  An_.resize(m, n);
  bn_.resize(m);
  scale_.resize(m);
  for (int i = 0; i < m; ++i) {
    double s = p.A.row(i).norm();
    scale_[i] = s > 0 ? s : 1.0;
    An_.row(i) = p.A.row(i) / scale_[i];
    bn_[i] = p.b[i] / scale_[i];
  }
  R_.setZero(n, n);
  d_.resize(n);
  z_.resize(n);
  rr_.resize(n);
  u_.setZero(n);
  slack_.resize(m);
  active_.assign(n, -1);
  is_active_.assign(m, 0);
  iq_ = 0;
  const double tol = 1e-10;
  const int max_iter = 10 * (n + m) + 10;

  while (true) {
    // Most violated inactive constraint.
    slack_.noalias() = An_ * r->x - bn_;
    int pick = -1;
    double worst = -tol * (1.0 + r->x.cwiseAbs().maxCoeff());
    for (int i = 0; i < m; ++i)
      if (!is_active_[i] && slack_[i] < worst) {
        worst = slack_[i];
        pick = i;
      }
    if (pick < 0) break;  // every constraint holds: optimal
    double u_pick = 0.0;

    while (true) {
      if (++r->iterations > max_iter) return r->status = QpStatus::kMaxIterations;
      auto a = An_.row(pick).transpose();
      d_.noalias() = J_.transpose() * a;
      // Primal direction in the null space of the active normals, dual direction for them.
      z_.noalias() = J_.rightCols(n - iq_) * d_.tail(n - iq_);
      if (iq_ > 0) rr_.head(iq_) = R_.topLeftCorner(iq_, iq_).triangularView<Eigen::Upper>().solve(d_.head(iq_));
      double t1 = kInf;
      int drop = -1;
      for (int j = 0; j < iq_; ++j)
        if (rr_[j] > kEps && u_[j] / rr_[j] < t1) {
          t1 = u_[j] / rr_[j];
          drop = j;
        }
      double za = z_.dot(a), s_pick = a.dot(r->x) - bn_[pick];
      double t2 = z_.norm() > kEps ? -s_pick / za : kInf;
      double t = std::min(t1, t2);
      if (t == kInf) {
        // No primal step and no constraint to release: the constraints cannot all hold.
        return r->status = QpStatus::kInfeasible;
      }
      if (t2 == kInf) {  // step in the dual space only, then release a constraint
        for (int j = 0; j < iq_; ++j) u_[j] -= t * rr_[j];
        u_pick += t;
        drop_constraint(n, drop);
        continue;
      }
      r->x += t * z_;
      for (int j = 0; j < iq_; ++j) u_[j] -= t * rr_[j];
      u_pick += t;
      if (t == t2) {  // full step: the picked constraint becomes active
        if (!add_constraint(n)) return r->status = QpStatus::kInfeasible;
        active_[iq_ - 1] = pick;
        u_[iq_ - 1] = u_pick;
        is_active_[pick] = 1;
        break;
      }
      drop_constraint(n, drop);  // partial step: release the blocking constraint, retry
    }
  }
  for (int j = 0; j < iq_; ++j) r->lambda[active_[j]] = u_[j] / scale_[active_[j]];
  r->objective = 0.5 * r->x.dot(p.H * r->x) + p.g.dot(r->x);
  return r->status = QpStatus::kSolved;
}

}  // namespace davil
