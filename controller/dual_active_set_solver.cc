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
  // Relative test: d = J' a scales with H^-1/2, so an absolute floor would call a constraint
  // dependent just because H is large.
  if (std::abs(d_[iq_]) <= kEps * d_.head(iq_ + 1).norm()) return false;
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
  r->x = llt_.solve(p.g);  // solved into x directly; negating the Solve would need a temporary
  r->x = -r->x;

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
  refinements_ = 0;
  x_ref_ = r;
  const double tol = 1e-10;
  const int max_iter = 10 * (n + m) + 10;

  while (true) {
    // Most violated inactive constraint.
    slack_.noalias() = An_ * r->x;  // product first: inside a sum it would be a temporary
    slack_ -= bn_;
    int pick = -1;
    double worst = 0.0;
    const double xmax = r->x.cwiseAbs().maxCoeff();
    for (int i = 0; i < m; ++i)
      if (!is_active_[i] && slack_[i] < -tol * (std::max(xmax, std::abs(bn_[i])) + 1e-300) && slack_[i] < worst) {
        worst = slack_[i];
        pick = i;
      }
    if (pick < 0) {
      // Every inactive row holds. Put drifted active rows back on equality; if that moved x,
      // look again (a near-active row may now be violated), else this is the optimum.
      if (refine()) continue;
      break;
    }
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
      // a is dependent on the active normals when d has (relatively) nothing left beyond them.
      bool dependent = d_.tail(n - iq_).norm() <= kEps * d_.norm();
      double t2 = dependent ? kInf : -s_pick / za;
      double t = std::min(t1, t2);
      if (t == kInf) {
        // No primal step and no constraint to release. That proves infeasibility only if the
        // active rows hold exactly: a large unconstrained minimum leaves x with cancellation
        // error that makes an active row's twin (an equality pair) look violated. Refine and
        // look again.
        if (refine()) break;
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
  // Final check over every row, active ones included, relative to the row's own scale.
  for (int i = 0; i < m; ++i)
    if (An_.row(i).dot(r->x) - bn_[i] < -kFinalTol * row_scale(i, r->x)) return r->status = QpStatus::kInfeasible;
  hx_.noalias() = p.H * r->x;
  r->objective = 0.5 * r->x.dot(hx_) + p.g.dot(r->x);
  return r->status = QpStatus::kSolved;
}

double DualActiveSetSolver::row_scale(int i, const Eigen::VectorXd& x) const {
  return std::max(x.cwiseAbs().maxCoeff(), std::abs(bn_[i])) + 1e-300;
}

// One correction of the active rows' drift with the solver's own factors: with J = L^-T Q and
// J' N = [R; 0] (N the active normals), the H-smallest step that puts every active row back on
// equality is dx = J1 R^-T res and keeps stationarity (Hx + g = N u) with du = R^-1 R^-T res,
// res = b_act - N'x. Runs when an active row is off by more than 1e-13 of its scale (cond(H)
// far beyond the controller's ~1e3); true if it moved x.
bool DualActiveSetSolver::refine() {
  const int k = iq_;
  if (k == 0) return false;
  double off = 0;
  for (int j = 0; j < k; ++j) {
    int i = active_[j];
    rr_[j] = bn_[i] - An_.row(i).dot(x_ref_->x);
    off = std::max(off, std::abs(rr_[j]) / row_scale(i, x_ref_->x));
  }
  if (off <= 1e-13 || ++refinements_ > kMaxRefinements) return false;
  auto R = R_.topLeftCorner(k, k).triangularView<Eigen::Upper>();
  d_.head(k) = R.transpose().solve(rr_.head(k));       // w = R^-T res
  x_ref_->x.noalias() += J_.leftCols(k) * d_.head(k);  // dx = J1 w
  rr_.head(k) = R.solve(d_.head(k));                   // du = R^-1 w
  for (int j = 0; j < k; ++j) u_[j] = std::max(0.0, u_[j] + rr_[j]);
  return true;
}

}  // namespace davil
