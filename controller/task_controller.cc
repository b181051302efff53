#include "controller/task_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "controller/dual_active_set_solver.h"
#include "robot/limits.h"
#include "controller/slsqp_solver.h"

namespace davil {

std::unique_ptr<ControlLaw> make_control_law(const DualArmModel& model, const TaskControllerConfig& c) {
  if (c.law == "ic") return std::make_unique<IcController>(model, c.ic);
  if (c.law == "ic-osc") return std::make_unique<OscIcController>(model, c.ic_osc);
  if (c.law != "qp") throw std::invalid_argument("unknown control law '" + c.law + "': valid laws are qp, ic, ic-osc");
  std::unique_ptr<QpSolver> solver;
  if (c.solver == "dual") solver = std::make_unique<DualActiveSetSolver>();
  else if (c.solver == "slsqp") solver = std::make_unique<SlsqpSolver>();
  else throw std::invalid_argument("unknown QP solver '" + c.solver + "': valid solvers are dual, slsqp");
  return std::make_unique<QpController>(model, std::move(solver), c.qp);
}

double parse_bandwidth(const std::string& value) {
  if (value == "off") return 0;
  if (value == "auto") return kBandwidthAuto;
  char* end = nullptr;
  const double w = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(w) || w <= 0)
    throw std::invalid_argument("bandwidth '" + value + "': choose auto, off or a positive number of rad/s");
  return w;
}

Vector6d bandwidth_capped(const Vector6d& K, const Matrix6d& mobility, double bandwidth) {
  // The modes of qdd_x = -Lambda^-1 K x: the eigenvalues of K^1/2 Lambda^-1 K^1/2 (symmetric).
  const Vector6d sk = K.cwiseSqrt();
  const Matrix6d S = sk.asDiagonal() * mobility * sk.asDiagonal();
  const double fastest = Eigen::SelfAdjointEigenSolver<Matrix6d>(S, Eigen::EigenvaluesOnly).eigenvalues()[5];
  const double w2 = bandwidth * bandwidth;
  return fastest > w2 ? Vector6d(K * (w2 / fastest)) : K;
}

namespace {
// bandwidth_max auto: kDelayedLoopBandwidth when the loop has a tick of delay, else none.
TaskControllerConfig resolved(TaskControllerConfig c) {
  if (c.loop_delay_ticks < 0) throw std::invalid_argument("loop delay: a number of ticks >= 0");
  if (c.bandwidth_max < 0) c.bandwidth_max = c.loop_delay_ticks > 0 ? kDelayedLoopBandwidth : 0;
  if (c.law != "qp") c.bandwidth_max = 0;  // the paper's baselines stay as the paper has them
  return c;
}
}  // namespace

TaskController::TaskController(const DualArmModel& model, const TaskControllerConfig& config)
    : model_(model),
      cfg_(resolved(config)),
      limits_(model.limits()),
      law_(make_control_law(model, config)),
      tanks_{StiffnessTank(config.tank), StiffnessTank(config.tank)} {}

void TaskController::start(const Plan& plan, const ArmStateView& first) {
  plan_ = plan;
  metrics_.reset();
  first_posture_ = first.q;
  // The QP law's only: the conventional IC baselines keep the first posture (the crate's IC run
  // is not placed toward the grasp posture: test_episodes).
  aim_posture_ = cfg_.posture != PostureReference::kStart && cfg_.law == "qp";
  grasp_posture_ = aim_posture_ ? grasp_posture(model_, plan_, first.q) : Vector14d(first.q);
  follow_carry_ = aim_posture_ && cfg_.posture == PostureReference::kPlan;
  if (follow_carry_) carry_.begin(model_, plan_, grasp_posture_);  // its knots: one a tick (step)
  follow_carry_ = follow_carry_ && !carry_.empty();
  grasp_close_s_ = 0;
  lift_start_s_ = lift_end_s_ = 0;
  bool lift_found = false;
  for (const PlanPhase& p : plan_.phases) {
    if (p.stage == kGrasp && p.phase == kClose) grasp_close_s_ = p.t_start;
    // The load is taken up over the pick's first phase: its lift, or the whole pick without one.
    if (p.stage == kPick && !lift_found) lift_start_s_ = p.t_start, lift_end_s_ = p.t_end, lift_found = true;
  }
  law_->set_posture(first_posture_);
  contact_posture_set_ = false;
  resume_tick_ = -1;
  resume_plan_ = plan_tick_ = 0;
  in_.ref = PlanSample();
  in_.has_tau_prev = false;
  for (int a = 0; a < 2; ++a) {
    tanks_[a].reset();
    last_error_[a].setZero();
    mobility_[a].setZero();
  }
  if (cfg_.bandwidth_max > 0) {  // the cap holds from the first tick on
    std::array<ArmDynamics, 2> dyn;
    model_.compute(first.q, first.qd, first.finger_width, &dyn);
    for (int a = 0; a < 2; ++a)
      mobility_[a] = dyn[a].J * dyn[a].M.llt().solve(dyn[a].J.transpose());
  }
}

void TaskController::resume_after_outage(int64_t state_tick) {
  resume_plan_ = plan_tick_;
  resume_tick_ = state_tick;
  in_.has_tau_prev = false;  // the driver's hold applied its own torques meanwhile
}

void TaskController::step(const ArmStateView& s, const std::array<Vector6d, 2>& K, ControlOutput* out) {
  in_.q = s.q;
  in_.qd = s.qd;
  in_.finger_width = s.finger_width;
  for (int a = 0; a < 2; ++a) {
    const Vector6d k = cfg_.bandwidth_max > 0 ? bandwidth_capped(K[a], mobility_[a], cfg_.bandwidth_max) : K[a];
    in_.K[a] = tanks_[a].admit(k, last_error_[a]);
  }
  double rate = 1;
  if (resume_tick_ < 0) {
    plan_tick_ = double(s.tick);
  } else {
    const double u = double(s.tick - resume_tick_), R = kResumeRampTicks;
    rate = std::min(1.0, u / R);
    plan_tick_ = resume_plan_ + (u < R ? u * u / (2 * R) : R / 2 + (u - R));
  }
  plan_.sample(plan_tick_ * cfg_.dt, &in_.ref);
  if (rate < 1) {  // the reference moves at the ramped speed
    in_.ref.object.twist *= rate;
    for (auto& e : in_.ref.ee) e.twist *= rate;
  }
  if (aim_posture_ && !contact_posture_set_ && grasp_close_s_ > 0) {
    // From the first posture to the grasp's, smoothly over the approach: a step would ask the
    // posture task for k_null times the whole difference at once (100 rad/s^2 per rad on joint 1).
    const double u = std::clamp(plan_tick_ * cfg_.dt / grasp_close_s_, 0.0, 1.0), s = u * u * (3 - 2 * u);
    law_->set_posture(first_posture_ + s * (grasp_posture_ - first_posture_));
  }
  if (!contact_posture_set_ && in_.ref.stage == kGrasp && in_.ref.phase == kClose) {
    law_->set_posture(s.q);  // the posture at contact, kept while the object is carried
    contact_posture_ = s.q;
    contact_posture_set_ = true;
  }
  if (follow_carry_ && !carry_.complete()) {
    carry_.solve_next();  // ~70 us a tick, over the approach's first 25 ticks
    if (plan_tick_ * cfg_.dt > carry_.t_start())
      while (!carry_.complete()) carry_.solve_next();  // a plan that picks that soon: the rest at once
  }
  if (follow_carry_ && contact_posture_set_ && plan_tick_ * cfg_.dt > carry_.t_start()) {
    carry_.reference(plan_tick_ * cfg_.dt, contact_posture_, &posture_q_, &posture_qd_, &posture_qdd_);
    law_->set_posture_motion(posture_q_, posture_qd_, posture_qdd_);
  }
  in_.load_weight = 0;
  if (cfg_.load_feedforward && in_.ref.grasped && lift_end_s_ > lift_start_s_) {
    const double u = std::clamp((plan_tick_ * cfg_.dt - lift_start_s_) / (lift_end_s_ - lift_start_s_), 0.0, 1.0);
    in_.load_weight = u * u * (3 - 2 * u) * plan_.mass * kGravity;
  }
  if (hook_) hook_(in_);
  law_->compute(in_, out);
  for (int a = 0; a < 2; ++a) {
    tanks_[a].fill(out->ee_error_rate[a], out->D[a], cfg_.dt);
    last_error_[a] = out->ee_error[a];
    mobility_[a] = out->mobility[a];
  }
  in_.tau_prev = out->tau;
  in_.has_tau_prev = true;
  if (!in_.ref.done) {
    metrics_.add(in_.ref, s.object, internal_force(s.tool, s.wrench), *out);
    metrics_.add_joints(s.q, s.qd, limits_);
  }
  if (in_.ref.done && !metrics_.finished()) metrics_.finish(s.object, plan_.phases.back().end);
}

}  // namespace davil
