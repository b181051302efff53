#include "controller/grasp_posture.h"

#include <stdexcept>

namespace davil {

PostureReference parse_posture(const std::string& value) {
  if (value == "plan") return PostureReference::kPlan;
  if (value == "grasp") return PostureReference::kGrasp;
  if (value == "start") return PostureReference::kStart;
  throw std::invalid_argument("posture '" + value + "': choose plan, grasp or start");
}

namespace {

// With the posture pull, a joint on its bound that the step pushes further out is locked: the
// hand's step and the pull are solved again over the other joints. Without it the clamp undoes
// that joint's part of every step, the hand's error it leaves is never corrected, and the solve
// fails where a solution exists (measured: the monitor's right wrist, held on its bound, failed
// 17-18 of the 25 carry knots on 5 of 13 goals, so the posture path stopped there). `step` and
// `pull` are unchanged when no joint is so pushed; else `pull` is the free joints' part.
void locked_step(const Eigen::Matrix<double, 6, 7>& J, const Vector6d& e, const Vector7d& preferred, const Vector7d& x,
                 const Vector7d& lo, const Vector7d& hi, double lambda, Vector7d* step, Vector7d* pull) {
  Eigen::Matrix<double, 6, 7> Js = J;
  Vector7d want = 0.5 * (preferred - x);
  bool free[7];
  for (int j = 0; j < 7; ++j) free[j] = true;
  for (int pass = 0; pass < 7; ++pass) {
    bool more = false;
    for (int j = 0; j < 7; ++j)
      if (free[j] && ((x[j] <= lo[j] && (*step)[j] < 0) || (x[j] >= hi[j] && (*step)[j] > 0))) {
        free[j] = false;
        Js.col(j).setZero();
        want[j] = 0;
        more = true;
      }
    if (!more) return;
    const Matrix6d JJt = Js * Js.transpose() + lambda * lambda * Matrix6d::Identity();
    // The pull in the free joints' exact null space (Js may have lost rank: a pseudo-inverse).
    *pull = want - Js.completeOrthogonalDecomposition().pseudoInverse() * (Js * want);
    *step = Js.transpose() * JJt.ldlt().solve(e) + *pull;
  }
}

// Damped least squares toward `target`, clamped `margin` inside the limits; with `preferred`, each
// step also pulls the redundancy toward it in the exact (undamped) null space - a damped one leaks
// the pull into the hand's pose - and convergence waits for that pull to settle.
bool solve_ik(const RobotModel& arm, const Pose& target, const Vector7d* preferred, double margin, int max_steps,
              Vector7d* q) {
  const ArmLimits& lim = arm.limits();
  const Vector7d lo = lim.q_min.array() + margin, hi = lim.q_max.array() - margin;
  Vector7d x = q->cwiseMax(lo).cwiseMin(hi);
  ArmDynamics d;
  for (int it = 0;; ++it) {
    arm.compute(x, Vector7d::Zero(), 0.04, &d);
    Vector6d e;
    e.head<3>() = target.p - d.tool.translation();
    e.tail<3>() = rotation_error(target.q, Eigen::Quaterniond(d.tool.linear()));
    const bool reached = e.head<3>().norm() < 5e-4 && e.tail<3>().norm() < 5e-3;
    if (it == max_steps) {
      *q = x;
      return reached;
    }
    Vector7d pull = Vector7d::Zero();
    if (preferred)
      pull = (Eigen::Matrix<double, 7, 7>::Identity() - d.J.transpose() * (d.J * d.J.transpose()).ldlt().solve(d.J)) *
             (0.5 * (*preferred - x));
    const double lambda = 0.05;
    const Matrix6d JJt = d.J * d.J.transpose() + lambda * lambda * Matrix6d::Identity();
    const Eigen::Matrix<double, 7, 6> Jp = d.J.transpose() * JJt.ldlt().solve(Matrix6d::Identity());
    Vector7d step = Jp * e + pull;
    // Settled when what the pull can still move has come to rest (a locked joint's push is not).
    if (preferred) locked_step(d.J, e, *preferred, x, lo, hi, lambda, &step, &pull);
    if (reached && pull.cwiseAbs().maxCoeff() < 1e-3) {
      *q = x;
      return true;
    }
    const double n = step.cwiseAbs().maxCoeff();
    if (n > 0.3) step *= 0.3 / n;  // at most 0.3 rad a step: stays on the branch it starts on
    x = (x + step).cwiseMax(lo).cwiseMin(hi);
  }
}

}  // namespace

bool inverse_kinematics(const RobotModel& arm, const Pose& target, double margin, int max_steps, Vector7d* q) {
  return solve_ik(arm, target, nullptr, margin, max_steps, q);
}

bool inverse_kinematics_near(const RobotModel& arm, const Pose& target, const Vector7d& preferred, double margin,
                             int max_steps, Vector7d* q) {
  return solve_ik(arm, target, &preferred, margin, max_steps, q);
}

Vector14d grasp_posture(const DualArmModel& model, const Plan& plan, const Vector14d& first) {
  Vector14d posture = first;
  if (plan.phases.empty()) return posture;
  const Pose& object = plan.phases.front().start;
  for (int a = 0; a < 2; ++a) {
    Vector7d q = first.segment<7>(7 * a);
    if (inverse_kinematics(model.arm(a), object * (a == 0 ? plan.grasp.left : plan.grasp.right), kPostureMargin,
                           kPostureIkSteps, &q))
      posture.segment<7>(7 * a) = q;
  }
  return posture;
}

}  // namespace davil
