#include "controller/carry_posture.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "controller/grasp_posture.h"

namespace davil {

double CarryPosture::smallest_singular_value(const RobotModel& arm, const Vector7d& q) {
  ArmDynamics d;
  arm.compute(q, Vector7d::Zero(), 0.0, &d);
  // sigma_min(J)^2 is the smallest eigenvalue of J J' (6 x 6, fixed size: no allocation).
  const Eigen::Matrix<double, 6, 6> JJt = d.J * d.J.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(JJt, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(es.eigenvalues()[0], 0.0));
}

void CarryPosture::begin(const DualArmModel& model, const Plan& plan, const Vector14d& grasp) {
  model_ = &model;
  plan_ = &plan;
  grasp_ = grasp;
  solved_ = 0;
  t_start_ = t_end_ = 0;
  bool found = false;
  for (const PlanPhase& p : plan.phases) {
    if (p.stage == kPick && !found) t_start_ = p.t_start, found = true;
    if (p.stage == kPlace) t_end_ = p.t_end;
  }
  if (!found || t_end_ <= t_start_) {
    t_start_ = t_end_ = 0;
    solved_ = kKnots;
    return;
  }
  h_ = (t_end_ - t_start_) / (kKnots - 1);
}

void CarryPosture::solve_next() {
  if (solved_ >= kKnots) return;
  Vector14d q = solved_ == 0 ? grasp_ : q_[solved_ - 1];
  PlanSample ref;
  plan_->sample(t_start_ + h_ * solved_, &ref);
  for (int a = 0; a < 2; ++a) {
    Vector7d qa = q.segment<7>(7 * a);
    // From the last knot, the redundancy pulled toward the grasp's posture: the arm keeps the
    // shape it grasped with (a sequence of plain least-squares steps let the crate's left elbow
    // wander into the crate), except where a joint margin bends it.
    if (inverse_kinematics_near(model_->arm(a), ref.ee[a].pose, grasp_.segment<7>(7 * a), kPostureMargin,
                                kKnotIkSteps, &qa) &&
        smallest_singular_value(model_->arm(a), qa) >= kKnotSigmaMin)
      q.segment<7>(7 * a) = qa;
  }
  q_[solved_++] = q;
}

void CarryPosture::solve(const DualArmModel& model, const Plan& plan, const Vector14d& grasp) {
  begin(model, plan, grasp);
  while (!complete()) solve_next();
}

void CarryPosture::at(double t, Vector14d* q, Vector14d* qd, Vector14d* qdd) const {
  const double u = std::clamp((t - t_start_) / h_, 0.0, double(kKnots - 1));
  const int k = std::min(int(u), kKnots - 2);
  const double f = u - k, f2 = f * f, f3 = f2 * f;
  // Tangents in knot units: central differences inside, zero at the ends.
  const auto tangent = [&](int i) -> Vector14d {
    if (i == 0 || i == kKnots - 1) return Vector14d::Zero();
    return 0.5 * (q_[i + 1] - q_[i - 1]);
  };
  const Vector14d &p0 = q_[k], &p1 = q_[k + 1];
  const Vector14d m0 = tangent(k), m1 = tangent(k + 1);
  *q = (2 * f3 - 3 * f2 + 1) * p0 + (f3 - 2 * f2 + f) * m0 + (-2 * f3 + 3 * f2) * p1 + (f3 - f2) * m1;
  const bool inside = t > t_start_ && t < t_end_;
  if (qd) *qd = inside ? Vector14d(((6 * f2 - 6 * f) * p0 + (3 * f2 - 4 * f + 1) * m0 + (-6 * f2 + 6 * f) * p1 + (3 * f2 - 2 * f) * m1) / h_)
                       : Vector14d::Zero();
  if (qdd) *qdd = inside ? Vector14d(((12 * f - 6) * p0 + (6 * f - 4) * m0 + (-12 * f + 6) * p1 + (6 * f - 2) * m1) / (h_ * h_))
                         : Vector14d::Zero();
}

void CarryPosture::reference(double t, const Vector14d& contact, Vector14d* q, Vector14d* qd, Vector14d* qdd) const {
  at(t, q, qd, qdd);
  const double T = t_end_ - t_start_, u = std::clamp((t - t_start_) / T, 0.0, 1.0);
  const bool inside = t > t_start_ && t < t_end_;
  const double s = u * u * (3 - 2 * u), ds = inside ? 6 * u * (1 - u) / T : 0, dds = inside ? (6 - 12 * u) / (T * T) : 0;
  const Vector14d offset = contact - q_[0];
  *q += (1 - s) * offset;
  *qd -= ds * offset;
  *qdd -= dds * offset;
}

}  // namespace davil
