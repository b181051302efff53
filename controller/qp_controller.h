// QpController: the paper's optimisation-based variable impedance controller for both arms.
// Each tick it solves for qdd = [qdd_L; qdd_R]:
//   min  w_imp sum |J qdd + Jd qd - Lambda^-1 f|^2 + w_pos sum |qdd - (K_null (q_r - q) - 2 sqrt(K_null) qd)|^2
//   s.t. q_min <= q + qd h + qdd h^2/2 <= q_max          (h = limit horizon)
//        -qd_max <= qd + qdd dt <= qd_max
//        qdd within each joint's braking bounds                 (limit_rows = kBraking only)
//        tau_min <= M qdd + h_bias <= tau_max
//        |M qdd + h_bias - tau_prev| <= rate_max dt               (kBraking only)
//        |p_L(t+h) - p_R(t+h)| <= W_G + tol               (while the object is held)
// and commands tau = M qdd* + h_bias. The distance constraint enters as cutting planes along the
// predicted hand separation: a first cut at qdd = 0, then up to kMaxCuts - 1 more along each
// solution's own separation while it still stretches the grasp (all cuts kept). The final
// solution is checked against the true distance (status kQpDistanceExceeded when it still
// stretches). A failed re-cut keeps the last feasible cut's solution; an infeasible first QP
// runs the fallback ladder - drop the distance cuts, then the joint position and velocity rows
// (kBraking: soften them with a heavily weighted slack under hard torque rows instead), then
// every constraint - and the tick is reported infeasible.
//
// Braking bounds (JointLimitRows::kBraking; docs/controller.md): the paper's rows look one tick
// (velocity) or one horizon (position) ahead as if the arm could stop at once. It cannot: the
// driver lets the torque change by 1 Nm a tick, so a joint's acceleration decays at a finite
// jerk, and its torque brakes it at a finite deceleration. A plan faster than the arms can follow
// then drives them past their limits. The braking bounds keep each joint inside the set it can
// still stop from (controller/braking_bound.h), and the torque rows hold the driver's rate limit
// so that the command is the torque the arm gets.
#pragma once
#include <memory>
#include <string>

#include "controller/control_law.h"
#include "controller/cooperative_task.h"
#include "controller/impedance_task.h"
#include "controller/qp_solver.h"
#include "robot/limits.h"

namespace davil {

// ControlOutput::qp_status values of this controller.
constexpr int kQpSolved = 0, kQpInfeasible = 1, kQpDistanceExceeded = 2;

// Which joint limit rows the QP holds: the paper's (one step or horizon ahead), or those plus the
// braking bounds and the rate rows (above). kBraking is the default (issue 28: limits kept by
// construction); the two give identical torques on every tick where neither a braking bound nor a
// rate row binds.
enum class JointLimitRows { kPaper, kBraking };
// "paper" | "braking"; throws std::invalid_argument naming the choices.
JointLimitRows parse_limit_rows(const std::string& name);

// The impedance task while the object is held: the paper's, one impedance per hand toward its own
// reference, or the cooperative one (controller/cooperative_task.h): K on the object's motion,
// a capped impedance on the hands' motion relative to each other. kCooperative is the default
// (docs/controller.md: at 100000 N/m it places what the per-hand law drops, at 36 N of squeeze
// against 439 N).
enum class TaskSpace { kPerHand, kCooperative };
// "per-hand" | "cooperative"; throws std::invalid_argument naming the choices.
TaskSpace parse_task_space(const std::string& name);

struct QpControllerConfig {
  double w_imp = 10.0, w_pos = 0.01;
  Vector7d k_null = (Vector7d() << 100, 100, 55, 55, 22.5, 20, 5).finished();  // 1/s^2
  double dt = 0.001;            // control step (velocity limits)
  double limit_horizon = 0.05;  // s, look-ahead for joint position limits and the hand distance
  double distance_tol = 0.01;   // m, allowed stretch of the grasp width W_G
  JointLimitRows limit_rows = JointLimitRows::kBraking;
  double torque_rate_max = kTorqueRateMax;  // Nm/s: the driver's rate limit (braking bounds)
  // Share of a joint's modelled jerk and deceleration the braking bounds rely on: the estimates
  // take one joint at a time (1/M_jj) while the others move too, and the model knows no object.
  double braking_share = 0.5;
  // Braking rows only. s: how long the velocity rows take to close the room to qd_max. One tick
  // (the paper's) lets the real condition's 0.01 rad/s of velocity noise move the bound by ~10
  // rad/s^2 a tick, more than the torque rate lets a wrist follow (docs/controller.md, "Noise at
  // the speed limit").
  double velocity_lead = 0.01;
  // rad: the braking bounds stop this far inside each position limit, so the disturbances they do
  // not model (a held object's push, the delay, noise) leave the true limit kept.
  double position_margin = 0.002;
  TaskSpace task_space = TaskSpace::kCooperative;
  CooperativeConfig cooperative;
};

class QpController : public ControlLaw {
 public:
  QpController(const DualArmModel& model, std::unique_ptr<QpSolver> solver, const QpControllerConfig& config = {});
  const char* name() const override { return "QP variable impedance"; }
  void set_posture(const Vector14d& q_ref) override {
    q_ref_ = q_ref;
    qd_ref_.setZero();
    qdd_ref_.setZero();
  }
  void set_posture_motion(const Vector14d& q_ref, const Vector14d& qd_ref, const Vector14d& qdd_ref) override {
    q_ref_ = q_ref;
    qd_ref_ = qd_ref;
    qdd_ref_ = qdd_ref;
  }
  void compute(const ControlInput& in, ControlOutput* out) override;

  static constexpr int kMaxCuts = 4;
  static constexpr double kDistanceSlack = 1e-6;  // m: numerical slack of the final distance check
  // Weight of a joint row's slack ((rad/s^2)^-2) in kBraking's softened rung: far above the
  // tasks' (w_imp |J qdd - c|^2 reaches ~1e6 at the stiffest K), so a limit gives way only as far
  // as the torque limits force it.
  static constexpr double kSlackWeight = 1e8;

  // The QP of the last tick with its cuts (before any fallback): for tests and benchmarks.
  const QpProblem& last_problem() const { return problem_; }
  int last_cuts() const { return cuts_; }
  // 0: the full QP (with its cuts) solved; 1..3: the fallback rung that produced the command
  // (1 without the cuts; 2 the torque rows only, or with kBraking the joint rows softened; 3 free).
  int last_fallback_level() const { return fallback_level_; }
  const Eigen::VectorXd& last_qdd() const { return result_.x; }
  const Eigen::VectorXd& last_lambda() const { return result_.lambda; }  // > 0: an active row
  QpSolver& solver() { return *solver_; }

 private:
  void build(const ControlInput& in);
  // Hand-distance cut along unit direction n, written into row `row` of problem_.
  void distance_row(const ControlInput& in, const Eigen::Vector3d& n, int row);
  // Hand separation predicted one limit horizon ahead for accelerations qdd (zero_ for none).
  Eigen::Vector3d predicted_separation(const ControlInput& in, const Eigen::VectorXd& qdd) const;
  bool distance_ok(const ControlInput& in, const Eigen::VectorXd& qdd) const;
  void build_softened();  // kBraking's second rung, from problem_

  const DualArmModel& model_;
  std::unique_ptr<QpSolver> solver_;
  QpControllerConfig cfg_;
  Vector14d q_ref_ = Vector14d::Zero(), qd_ref_ = Vector14d::Zero(), qdd_ref_ = Vector14d::Zero();
  std::array<ArmDynamics, 2> dyn_;
  std::array<ImpedanceTerms, 2> terms_;
  CooperativeTerms coop_;
  QpProblem problem_, reduced_, softened_;
  QpResult result_, softened_result_;
  Eigen::VectorXd best_ = Eigen::VectorXd::Zero(14);
  int cuts_ = 0, fallback_level_ = 0;
  double grasp_width_ = 0;
  const Eigen::VectorXd zero_ = Eigen::VectorXd::Zero(14);
};

}  // namespace davil
