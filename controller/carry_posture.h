// The posture task's reference through the carry: the joint postures along the plan's own path.
//
// Why: from the grasp's close on, the posture task held the posture at contact, and the
// redundancy drifted from it as the object turned toward its goal. On landscape goal 102 the
// 0.5 kg monitor's right wrist (joint 7, which turns the hand about its axis) ran onto its limit at
// the end of the carry at every K from 6400 N/m up, the QP went infeasible and the monitor fell
// (docs/controller.md, "A joint limit at the end of a carry"). The goal sampler already checks
// that both arms reach the whole path within 0.05 rad of their limits (env/workspace.h). This
// gives the controller that path: IK at the object reference every kKnotSeconds of the pick and
// place stages, each seeded from the last, so the reference ends at the goal's own posture.
#pragma once
#include <array>

#include "controller/dual_arm_model.h"
#include "trajectory/plan.h"

namespace davil {

class CarryPosture {
 public:
  static constexpr int kKnots = 25;
  // IK steps a knot: each starts from the last knot, 0.25 s of the plan away, and converges in
  // under 25 (78 plans of the landscape's and the tests' goals). The cap bounds the tick that
  // solves a knot that is not found: 300 steps took 2.4 ms, past the 1 ms tick.
  static constexpr int kKnotIkSteps = 40;
  // A knot whose Jacobian's smallest singular value is below this is not taken (the arm keeps its
  // last knot, as for a knot not found): the pull toward the grasp's posture led the stool's
  // right arm on landscape goal 102 into a singularity at the end of the place (0.007 at the last
  // knot found, 0.0015 in closed loop), where both arms' torques swung at the driver's rate and
  // the 5 kg stool dropped at 25600 N/m and up (docs/controller.md, "Noise at the speed limit").
  static constexpr double kKnotSigmaMin = 0.01;
  // sigma_min of the arm's 6 x 7 Jacobian at q; allocates nothing.
  static double smallest_singular_value(const RobotModel& arm, const Vector7d& q);
  // Solves the knots from `grasp` (the posture at the plan's grasp, grasp_posture.h); allocates
  // nothing. An arm whose knot is not found keeps its last one. All at once (solve: ~1.7 ms,
  // controller_bench), or one knot per call to solve_next after begin, so the 1 kHz loop spreads
  // them over the approach's first ticks (model and plan must outlive the solve).
  void solve(const DualArmModel& model, const Plan& plan, const Vector14d& grasp);
  void begin(const DualArmModel& model, const Plan& plan, const Vector14d& grasp);
  void solve_next();
  bool complete() const { return solved_ >= kKnots; }
  bool empty() const { return t_end_ <= t_start_; }
  double t_start() const { return t_start_; }  // plan time the pick starts
  double t_end() const { return t_end_; }      // ... and the place ends
  // The path's posture at plan time t, with its velocity and acceleration: a cubic Hermite
  // spline through the knots (Catmull-Rom tangents, at rest at both ends, as the plan is), so the
  // posture task can feed them forward. Clamped to the ends.
  void at(double t, Vector14d* q, Vector14d* qd = nullptr, Vector14d* qdd = nullptr) const;
  // The reference from the close on: the posture at contact moved along the path, its offset
  // from the path fading (smoothstep) to zero by the end of the place.
  void reference(double t, const Vector14d& contact, Vector14d* q, Vector14d* qd, Vector14d* qdd) const;

 private:
  std::array<Vector14d, kKnots> q_{};
  const DualArmModel* model_ = nullptr;
  const Plan* plan_ = nullptr;
  Vector14d grasp_ = Vector14d::Zero();
  int solved_ = 0;
  double t_start_ = 0, t_end_ = 0, h_ = 1;  // h_: seconds between knots
};

}  // namespace davil
