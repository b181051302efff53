// What every controller (QP variable impedance, classical impedance, gravity hold) takes and
// gives each tick. Joint vectors are [left 7 | right 7]; arm 0 is the left arm.
#pragma once
#include <array>

#include "controller/dual_arm_model.h"
#include "trajectory/plan.h"

namespace davil {


struct ControlInput {
  Vector14d q = Vector14d::Zero(), qd = Vector14d::Zero();
  std::array<double, 2> finger_width{};
  PlanSample ref;                 // references sampled from the plan at this tick
  std::array<Vector6d, 2> K{};    // stiffness per arm: kx ky kz (N/m), k_phi k_theta k_psi (Nm/rad)
  // The torque commanded last tick, which the driver's rate limit counts from (none at an
  // episode's start or after an outage, when the driver's hold applied its own).
  Vector14d tau_prev = Vector14d::Zero();
  bool has_tau_prev = false;
  // N: the held object's weight the law feeds forward, half at each hand's tool point, as a
  // payload in the arms' gravity model (libfranka's setLoad does the same): add_held_load. 0: none
  // (the paper's: the impedance carries the load by deflection, mg / 2K).
  double load_weight = 0;
};

struct ControlOutput {
  Vector14d tau = Vector14d::Zero();     // full joint torque, gravity included
  std::array<double, 2> finger_width{}, finger_force{};
  std::array<Pose, 2> x;                 // measured tool poses
  std::array<Vector6d, 2> ee_error{};    // position (m), orientation (rad)
  std::array<Vector6d, 2> ee_error_rate{};  // its rate: reference twist minus the hand's (m/s, rad/s)
  std::array<Matrix6d, 2> D{};           // damping used
  // J M^-1 J' per hand: the task acceleration per unit wrench (Lambda^-1), what sets the
  // bandwidth sqrt(K / Lambda) a stiffness asks for; 0 when the law does not compute it.
  std::array<Matrix6d, 2> mobility{};
  int qp_status = -1;                    // 0 solved, 1 infeasible (fallback ran), 2 hand distance exceeded, -1 no QP
  int qp_iterations = 0;
  double qp_solve_us = 0;
};

// The held load in the arms' gravity model, as every law has it: each hand holds half its weight
// up, J_z' (w / 2) more bias (the object's centre taken at the hands' midpoint, where every
// object's first grasp pair has it within 9 mm: docs/controller.md).
inline void add_held_load(const ControlInput& in, std::array<ArmDynamics, 2>* dyn) {
  if (in.load_weight > 0)
    for (auto& d : *dyn) d.h += 0.5 * in.load_weight * d.J.row(2).transpose();
}

// The gripper command from the plan and "no QP" figures: the tail of every law without a QP.
inline void command_gripper_without_qp(const ControlInput& in, ControlOutput* out) {
  out->finger_width = in.ref.finger_width;
  out->finger_force = in.ref.finger_force;
  out->qp_status = -1;
  out->qp_iterations = 0;
  out->qp_solve_us = 0;
}

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  virtual const char* name() const = 0;
  // Posture reference for the posture task / null space (set at reset and at grasp contact).
  virtual void set_posture(const Vector14d& q_ref) = 0;
  // A moving posture reference, its velocity and acceleration fed forward (the QP law's posture
  // task; the IC laws take the posture only).
  virtual void set_posture_motion(const Vector14d& q_ref, const Vector14d& /*qd_ref*/, const Vector14d& /*qdd_ref*/) {
    set_posture(q_ref);
  }
  virtual void compute(const ControlInput& in, ControlOutput* out) = 0;
};

}  // namespace davil
