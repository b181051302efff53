// OscIcController ("ic-osc"): impedance control with the QP controller's operational-space
// damping and no QP - the same impedance law, without constraints or J-dot feed-forward:
//   tau = J' (K e + D ed) + h + (I - J' Jbar') M (K_null (q_r - q) - 2 sqrt(K_null) qd)
// with D = sqrt(Lambda) sqrt(K) + sqrt(K) sqrt(Lambda) and the dynamically consistent
// null-space projector (Jbar = M^-1 J' Lambda). Against the conventional IC (ic_controller.h)
// it isolates the damping design; against the QP, the constraints.
#pragma once
#include "controller/control_law.h"
#include "controller/impedance_task.h"

namespace davil {

struct OscIcControllerConfig {
  Vector7d k_null = (Vector7d() << 100, 100, 55, 55, 22.5, 20, 5).finished();  // 1/s^2
};

class OscIcController : public ControlLaw {
 public:
  explicit OscIcController(const DualArmModel& model, const OscIcControllerConfig& config = {}) : model_(model), cfg_(config) {}
  const char* name() const override { return "operational-space impedance (ic-osc)"; }
  void set_posture(const Vector14d& q_ref) override { q_ref_ = q_ref; }
  void compute(const ControlInput& in, ControlOutput* out) override;

 private:
  const DualArmModel& model_;
  OscIcControllerConfig cfg_;
  Vector14d q_ref_ = Vector14d::Zero();
  std::array<ArmDynamics, 2> dyn_;
  ImpedanceTerms terms_;
};

}  // namespace davil
