// IcController: the classical impedance controller baseline (IC), no QP:
//   tau = J' (K e + D ed) + h + (I - J' Jbar') M (K_null (q_r - q) - 2 sqrt(K_null) qd)
// with the same critically damped D as the QP controller and the dynamically consistent
// null-space projector (Jbar = M^-1 J' Lambda), so the posture term cannot disturb the task.
#pragma once
#include "controller/control_law.h"
#include "controller/impedance_task.h"

namespace davil {

struct IcControllerConfig {
  Vector7d k_null = (Vector7d() << 100, 100, 55, 55, 22.5, 20, 5).finished();  // 1/s^2
};

class IcController : public ControlLaw {
 public:
  explicit IcController(const DualArmModel& model, const IcControllerConfig& config = {}) : model_(model), cfg_(config) {}
  const char* name() const override { return "classical impedance (IC)"; }
  void set_posture(const Vector14d& q_ref) override { q_ref_ = q_ref; }
  void compute(const ControlInput& in, ControlOutput* out) override;

 private:
  const DualArmModel& model_;
  IcControllerConfig cfg_;
  Vector14d q_ref_ = Vector14d::Zero();
  std::array<ArmDynamics, 2> dyn_;
  ImpedanceTerms terms_;
};

}  // namespace davil
