#include "controller/task_controller.h"

#include <stdexcept>

#include "controller/dual_active_set_solver.h"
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

TaskController::TaskController(const DualArmModel& model, const TaskControllerConfig& config)
    : model_(model), cfg_(config), law_(make_control_law(model, config)) {}

void TaskController::start(const Plan& plan, const ArmStateView& first) {
  plan_ = plan;
  metrics_.reset();
  law_->set_posture(first.q);
  contact_posture_set_ = false;
  in_.ref = PlanSample();
}

void TaskController::step(const ArmStateView& s, const std::array<Vector6d, 2>& K, ControlOutput* out) {
  in_.q = s.q;
  in_.qd = s.qd;
  in_.finger_width = s.finger_width;
  in_.K = K;
  plan_.sample(double(s.tick) * cfg_.dt, &in_.ref);
  if (!contact_posture_set_ && in_.ref.stage == kGrasp && in_.ref.phase == kClose) {
    law_->set_posture(s.q);  // the posture at contact, kept while the object is carried
    contact_posture_set_ = true;
  }
  if (hook_) hook_(in_);
  law_->compute(in_, out);
  if (!in_.ref.done) metrics_.add(in_.ref, s.object, internal_force(s.tool, s.wrench), *out);
  if (in_.ref.done && !metrics_.finished()) metrics_.finish(s.object, plan_.phases.back().end);
}

}  // namespace davil
