// The posture task's reference for the approach: the joint posture that holds the grasp.
//
// Why: the posture task only steers what the impedance task leaves free (the arm's redundancy),
// and it used to pull toward the episode's first posture (the ready pose) while the hand went to
// the grasp. The redundancy then settled wherever the weak pull allowed: measured, a stockpot
// grasp ending 0.007 rad from a joint limit (then dropped on the pick, 5 kg, goal 20002, 12800
// N/m), and a laptop approach in the real condition whose right wrist spun up to its velocity
// limit (25600 N/m). With the grasp's own posture as the reference - a solution of both hands'
// grasp poses kept 0.05 rad inside every joint limit, found from the first posture - both place
// the object (docs/controller.md, "The posture reference").
#pragma once
#include <string>

#include "controller/control_law.h"
#include "trajectory/plan.h"

namespace davil {

// Damped least squares from *q toward the tool pose `target`, every joint kept `margin` inside its
// limits. True when within 0.5 mm and 5 mrad after at most max_steps; *q holds the last iterate.
bool inverse_kinematics(const RobotModel& arm, const Pose& target, double margin, int max_steps, Vector7d* q);
// The same, with the redundancy pulled toward `preferred` (each step's null-space part): of the
// postures that reach `target`, about the one nearest `preferred`. True when the pose is within
// the tolerances above and the pull has settled (its step below 1e-4 rad).
bool inverse_kinematics_near(const RobotModel& arm, const Pose& target, const Vector7d& preferred, double margin,
                             int max_steps, Vector7d* q);

// Both arms' posture at the plan's grasp (the object's start pose times each hand's grasp), from
// `first`; an arm whose solution is not found keeps its part of `first`.
Vector14d grasp_posture(const DualArmModel& model, const Plan& plan, const Vector14d& first);

// The QP law's posture reference (docs/controller.md, "The posture reference"):
//  - kPlan: the grasp's posture on the approach, then the postures along the plan's path through
//    the carry to the goal's own (carry_posture.h): the default;
//  - kGrasp: the grasp's posture on the approach, then the posture at contact held (issue 28's
//    first design);
//  - kStart: the episode's first posture until the close, then the posture at contact (the paper's).
enum class PostureReference { kPlan, kGrasp, kStart };

// "plan" | "grasp" | "start"; throws std::invalid_argument naming them.
PostureReference parse_posture(const std::string& value);

constexpr double kPostureMargin = 0.05;  // rad inside every joint limit (as the workspace's)
constexpr int kPostureIkSteps = 300;     // from the ready posture the grasp is far

}  // namespace davil
