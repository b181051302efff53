// IcController ("ic"): the conventional Cartesian impedance controller (Hogan 1985) as users
// know it from Franka's own cartesian impedance example - no QP, no RL - for both arms:
//   tau = J' (K e + D (xd_r - J qd)) + h + (I - J' J+') (k_null (q_r - q) - 2 sqrt(k_null) qd)
// e = [p_r - p; log(q_r q^-1)], D = 2 sqrt(K) per axis (critically damped for a unit mass: it
// does not know the arm's or the object's inertia), h = C qd + g, J+ the (lightly damped)
// Moore-Penrose pseudo-inverse, k_null a joint stiffness in Nm/rad toward the posture reference.
// The torque rate limit (1 Nm per ms) is the driver's CommandGuard, as on the real robot.
#pragma once
#include "controller/control_law.h"

namespace davil {

struct IcControllerConfig {
  double k_null = 10.0;        // Nm/rad, every joint
  double pinv_damping = 1e-3;  // lambda in J' (J J' + lambda^2 I)^-1
};

class IcController : public ControlLaw {
 public:
  explicit IcController(const DualArmModel& model, const IcControllerConfig& config = {}) : model_(model), cfg_(config) {}
  const char* name() const override { return "conventional impedance (ic)"; }
  void set_posture(const Vector14d& q_ref) override { q_ref_ = q_ref; }
  void compute(const ControlInput& in, ControlOutput* out) override;

 private:
  const DualArmModel& model_;
  IcControllerConfig cfg_;
  Vector14d q_ref_ = Vector14d::Zero();
  std::array<ArmDynamics, 2> dyn_;
};

}  // namespace davil
