#include "controller/qp_controller.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "controller/braking_bound.h"
#include "controller/impedance_task.h"

namespace davil {

namespace {
constexpr int kBoxRows = 28, kTorqueRows = 28;  // both arms: 2 x 7 lower/upper
constexpr int kFixedRows = kBoxRows + kTorqueRows;
}

JointLimitRows parse_limit_rows(const std::string& name) {
  if (name == "paper") return JointLimitRows::kPaper;
  if (name == "braking") return JointLimitRows::kBraking;
  throw std::invalid_argument("limit rows '" + name + "': choose paper or braking");
}

TaskSpace parse_task_space(const std::string& name) {
  if (name == "per-hand") return TaskSpace::kPerHand;
  if (name == "cooperative") return TaskSpace::kCooperative;
  throw std::invalid_argument("task space '" + name + "': choose per-hand or cooperative");
}

QpController::QpController(const DualArmModel& model, std::unique_ptr<QpSolver> solver, const QpControllerConfig& config)
    : model_(model), solver_(std::move(solver)), cfg_(config) {}

void QpController::build(const ControlInput& in) {
  // Room for every cut up front (unused cut rows stay 0 >= -1, never active): the buffers
  // keep their size from tick to tick, so the 1 kHz path does not allocate.
  problem_.resize(14, kFixedRows + kMaxCuts);
  for (int r = kFixedRows; r < kFixedRows + kMaxCuts; ++r) problem_.b[r] = -1.0;
  cuts_ = 0;
  grasp_width_ = (in.ref.ee[0].pose.p - in.ref.ee[1].pose.p).norm();
  const double h = cfg_.limit_horizon, dt = cfg_.dt;
  for (int a = 0; a < 2; ++a) impedance_terms(dyn_[a], in.qd.segment<7>(7 * a), in.ref.ee[a], in.K[a], &terms_[a]);
  // From the close phase on: the fingers closing on the object couple the hands already (measured:
  // the per-hand law until the pick chatters on a stiff 5 kg stockpot and drops it).
  const bool cooperative = cfg_.task_space == TaskSpace::kCooperative &&
                           (in.ref.grasped || (in.ref.stage == kGrasp && in.ref.phase == kClose));
  if (cooperative)
    cooperative_accelerations({dyn_[0].tool.translation(), dyn_[1].tool.translation()}, terms_, in.K, cfg_.cooperative,
                              cfg_.dt, &coop_);
  else
    coop_.load_started = false;  // the load filter starts again at the next grasp
  for (int a = 0; a < 2; ++a) {
    const ArmDynamics& d = dyn_[a];
    ImpedanceTerms& it = terms_[a];
    const ArmLimits& lim = model_.arm(a).limits();
    Vector7d q = in.q.segment<7>(7 * a), qd = in.qd.segment<7>(7 * a);
    // Impedance task: J qdd should equal the hand's task acceleration minus Jd qd: Lambda^-1 f
    // (per hand), or the cooperative task's.
    Vector6d c;
    if (cooperative) c = coop_.xdd[a] - d.Jdqd;
    else c = it.Lambda_inv * it.f - d.Jdqd;
    // Posture task pulls toward the posture reference, critically damped.
    // A moving reference's velocity and acceleration are fed forward (zero for a held one: then
    // this is k (q_r - q) - 2 sqrt(k) qd to the bit), else the pull lags it by ~2 qd_r / sqrt(k).
    Vector7d b = qdd_ref_.segment<7>(7 * a) + cfg_.k_null.cwiseProduct(q_ref_.segment<7>(7 * a) - q) +
                 2.0 * cfg_.k_null.cwiseSqrt().cwiseProduct(qd_ref_.segment<7>(7 * a) - qd);
    problem_.H.block<7, 7>(7 * a, 7 * a) =
        2.0 * (cfg_.w_imp * d.J.transpose() * d.J + cfg_.w_pos * Eigen::Matrix<double, 7, 7>::Identity());
    problem_.g.segment<7>(7 * a) = -2.0 * (cfg_.w_imp * d.J.transpose() * c + cfg_.w_pos * b);
    // The acceleration last tick's torque gives now, and how far one tick of the driver's rate
    // moves each joint's own (braking rows only: the rate rows count from that torque).
    const bool braking = cfg_.limit_rows == JointLimitRows::kBraking;
    // The velocity rows close their room in one tick (the paper's) or, with the braking rows, over
    // velocity_lead (the paper's row too, or it would bind first): a noisy qd then moves them by
    // noise / lead a tick.
    const double lead = braking ? std::max(dt, cfg_.velocity_lead) : dt;
    Vector7d a_now = Vector7d::Zero(), fall = Vector7d::Zero();
    if (braking && in.has_tau_prev) {
      const Eigen::Matrix<double, 7, 7> Minv = d.M.inverse();
      a_now = Minv * (in.tau_prev.segment<7>(7 * a) - d.h);
      fall = cfg_.torque_rate_max * dt * Minv.diagonal();
    }
    for (int j = 0; j < 7; ++j) {
      int i = 7 * a + j;
      double lo = std::max(2.0 * (lim.q_min[j] - q[j] - qd[j] * h) / (h * h), (-lim.qd_max[j] - qd[j]) / lead);
      double hi = std::min(2.0 * (lim.q_max[j] - q[j] - qd[j] * h) / (h * h), (lim.qd_max[j] - qd[j]) / lead);
      if (braking) {
        // One joint at a time: a torque change dtau moves its acceleration by dtau / M_jj, and
        // braking toward q_max takes -tau_max against the bias h (toward q_min, +tau_max).
        const double share = cfg_.braking_share, m = d.M(j, j), t = lim.tau_max[j];
        const double jerk = share * cfg_.torque_rate_max / m;
        BrakingCapacity up{jerk, share * std::max(t + d.h[j], 0.1 * t) / m};
        BrakingCapacity down{jerk, share * std::max(t - d.h[j], 0.1 * t) / m};
        const double margin = cfg_.position_margin;
        lo = std::max(lo, braking_lower_bound(q[j], qd[j], lim.q_min[j] + margin, lim.qd_max[j], down, dt, lead));
        hi = std::min(hi, braking_upper_bound(q[j], qd[j], lim.q_max[j] - margin, lim.qd_max[j], up, dt, lead));
        // A joint that can no longer stop inside its limit (a held object or a contact pushed it,
        // or noise and the delay did) is asked to brake at its capacity, and no faster than the
        // torque rate lets its acceleration fall from last tick's. A bound past either is a demand
        // no torque meets, which the softened rung would chase through the other joints' coupling
        // at their torque limits (measured: the monitor on landscape goal 102, its right wrist
        // 1 mrad past its limit, 87 Nm commanded, dropped; docs/controller.md).
        double floor_hi = -up.decel, floor_lo = down.decel;
        if (in.has_tau_prev) {
          floor_hi = std::max(floor_hi, a_now[j] - fall[j]);
          floor_lo = std::min(floor_lo, a_now[j] + fall[j]);
        }
        hi = std::max(hi, floor_hi);
        lo = std::min(lo, floor_lo);
      }
      problem_.A(i, i) = 1.0;
      problem_.b[i] = lo;
      problem_.A(14 + i, i) = -1.0;
      problem_.b[14 + i] = -hi;
      // Torque limits: tau_min <= M qdd + h <= tau_max.
      problem_.A.block<1, 7>(kBoxRows + i, 7 * a) = d.M.row(j);
      problem_.b[kBoxRows + i] = -lim.tau_max[j] - d.h[j];
      problem_.A.block<1, 7>(kBoxRows + 14 + i, 7 * a) = -d.M.row(j);
      problem_.b[kBoxRows + 14 + i] = d.h[j] - lim.tau_max[j];
      if (braking && in.has_tau_prev) {
        // The driver's rate limit, so the command is the torque the arm gets (a clamped one
        // would not brake as the braking bounds count on). From beyond a torque limit: back.
        const double step = cfg_.torque_rate_max * dt, prev = in.tau_prev[i];
        double t_lo = std::max(-lim.tau_max[j], prev - step), t_hi = std::min(lim.tau_max[j], prev + step);
        if (t_lo > t_hi) t_lo = t_hi = std::clamp(prev, -lim.tau_max[j], lim.tau_max[j]);
        problem_.b[kBoxRows + i] = t_lo - d.h[j];
        problem_.b[kBoxRows + 14 + i] = d.h[j] - t_hi;
      }
    }
  }
  if (in.ref.grasped) {
    Eigen::Vector3d sep = predicted_separation(in, zero_);
    distance_row(in, sep.normalized(), kFixedRows + cuts_++);
  }
}

Eigen::Vector3d QpController::predicted_separation(const ControlInput& in, const Eigen::VectorXd& qdd) const {
  const double h = cfg_.limit_horizon;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int a = 0; a < 2; ++a) {
    const ArmDynamics& d = dyn_[a];
    Eigen::Vector3d p = d.tool.translation() + h * d.J.topRows<3>() * in.qd.segment<7>(7 * a) +
                        0.5 * h * h * d.J.topRows<3>() * qdd.segment<7>(7 * a);
    s += a == 0 ? p : Eigen::Vector3d(-p);
  }
  return s;
}

void QpController::distance_row(const ControlInput& in, const Eigen::Vector3d& n, int row) {
  // n' s(qdd) <= W_G + tol, with s affine in qdd:  -n' (h^2/2)(Jp_L qdd_L - Jp_R qdd_R) >= n' s(0) - W_G - tol
  const double h = cfg_.limit_horizon;
  Eigen::Vector3d s0 = predicted_separation(in, zero_);
  problem_.A.row(row).setZero();
  problem_.A.block<1, 7>(row, 0) = -0.5 * h * h * n.transpose() * dyn_[0].J.topRows<3>();
  problem_.A.block<1, 7>(row, 7) = 0.5 * h * h * n.transpose() * dyn_[1].J.topRows<3>();
  problem_.b[row] = n.dot(s0) - grasp_width_ - cfg_.distance_tol;
}

void QpController::build_softened() {
  // x = [qdd; s]: each joint's box row pair relaxed by its own s (s >= 0 at the optimum, since a
  // negative s only tightens), s^2 weighted far above the tasks; the torque rows stay hard. Always
  // feasible (qdd = M^-1 (tau - h) for any tau in the box, s large), so the arms brake as hard as
  // their torque allows instead of losing their limits.
  const int n = 14 + 14, m = kFixedRows;
  if (softened_.A.rows() != m || softened_.A.cols() != n) softened_.resize(n, m);
  softened_.H.setZero();
  softened_.g.setZero();
  softened_.A.setZero();
  softened_.H.topLeftCorner(14, 14) = problem_.H;
  softened_.H.bottomRightCorner(14, 14).diagonal().setConstant(2.0 * kSlackWeight);
  softened_.g.head(14) = problem_.g;
  softened_.A.topLeftCorner(m, 14) = problem_.A.topRows(m);
  for (int i = 0; i < 14; ++i) {
    softened_.A(i, 14 + i) = 1.0;       // qdd_i + s_i >= lo_i
    softened_.A(14 + i, 14 + i) = 1.0;  // -qdd_i + s_i >= -hi_i
  }
  softened_.b = problem_.b.head(m);
}

bool QpController::distance_ok(const ControlInput& in, const Eigen::VectorXd& qdd) const {
  return predicted_separation(in, qdd).norm() <= grasp_width_ + cfg_.distance_tol + kDistanceSlack;
}

void QpController::compute(const ControlInput& in, ControlOutput* out) {
  model_.compute(in.q, in.qd, in.finger_width, &dyn_);
  add_held_load(in, &dyn_);  // the torque rows, the braking capacities and the command all see it
  build(in);
  auto t0 = std::chrono::steady_clock::now();
  QpStatus st = solver_->solve(problem_, &result_);
  int iterations = result_.iterations;
  int status = st == QpStatus::kSolved ? kQpSolved : kQpInfeasible;
  if (st == QpStatus::kSolved && in.ref.grasped) {
    // Cutting planes for |s(qdd)| <= W_G + tol: each cut along the last solution's own
    // separation is implied by the true constraint, so the cuts are kept (an outer polytope
    // that tightens) and an infeasible cut set proves the true problem infeasible. On such a
    // failure the last feasible cut's solution is kept: it meets every other constraint.
    while (!distance_ok(in, result_.x) && cuts_ < kMaxCuts) {
      best_ = result_.x;
      distance_row(in, predicted_separation(in, result_.x).normalized(), kFixedRows + cuts_++);
      st = solver_->solve(problem_, &result_);
      iterations += result_.iterations;
      if (st != QpStatus::kSolved) {
        result_.x = best_;
        st = QpStatus::kSolved;
        break;
      }
    }
    // Checked against the true distance, not the cuts: a stretch left after the last cut (or
    // kept from the last feasible cut) is reported, never passed off as solved.
    if (!distance_ok(in, result_.x)) status = kQpDistanceExceeded;
  }
  if (st != QpStatus::kSolved) {
    // Fallback ladder: without the distance cuts; then with torque limits only (kBraking: the
    // joint rows softened under them); then free.
    const int keep[3] = {kFixedRows, kTorqueRows, 0};
    const bool soften = cfg_.limit_rows == JointLimitRows::kBraking;
    for (int level = 0; level < 3 && st != QpStatus::kSolved; ++level) {
      if (level == 1 && soften) {
        build_softened();
        st = solver_->solve(softened_, &softened_result_);
        result_.x = softened_result_.x.head(14);
        result_.lambda = softened_result_.lambda;
        result_.iterations = softened_result_.iterations;
      } else {
        int m = keep[level];
        reduced_.H = problem_.H;
        reduced_.g = problem_.g;
        reduced_.A = problem_.A.middleRows(kFixedRows - m, m);
        reduced_.b = problem_.b.segment(kFixedRows - m, m);
        st = solver_->solve(reduced_, &result_);
      }
      iterations += result_.iterations;
      fallback_level_ = level + 1;
    }
  } else {
    fallback_level_ = 0;
  }
  out->qp_solve_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  out->qp_iterations = iterations;
  out->qp_status = status;
  for (int a = 0; a < 2; ++a) {
    const ArmDynamics& d = dyn_[a];
    Vector7d qdd = st == QpStatus::kSolved ? Vector7d(result_.x.segment<7>(7 * a)) : Vector7d::Zero();
    out->tau.segment<7>(7 * a) = d.M * qdd + d.h;
    out->D[a] = terms_[a].D;
    out->mobility[a] = terms_[a].Lambda_inv;
    out->ee_error[a] = terms_[a].e;
    out->ee_error_rate[a] = terms_[a].ed;
    out->x[a] = Pose::from(d.tool);
  }
  out->finger_width = in.ref.finger_width;
  out->finger_force = in.ref.finger_force;
}

}  // namespace davil
