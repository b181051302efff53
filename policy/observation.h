// The policy's observation (paper §III-A, 69 values), built the same way in one process and in
// the policy_server from ARM_STATE, PLAN and TASK_REQUEST:
//   0-6    Δx_L: tool position error p_ref - p (3) and orientation error q_ref⁻¹ q (4, w >= 0),
//          against the plan's reference at this tick (the controller samples the same plan)
//   7-13   Δx_R
//   14-20  object pose: position (3) and quaternion (4, w >= 0), as the driver reports it
//   21-34  q_L, q_R
//   35-46  wrist wrenches, left then right, force then torque, hand frame
//   47-52  the previous K, as ln K (the policy's bins are geometric; first decision: the
//          middle bins)
//   53-60  sinusoidal embedding of the time (position = decision index)
//   61-68  sinusoidal embedding of the mass (position = mass in kg)
// Embeddings as Vaswani et al.: sin(pos / 10000^(2i/8)), cos(...) for i = 0..3.
// "Ours + goal" (issue 29; our extension beyond the paper, config key observe_goal) appends:
//   69-71  the plan's goal for the object minus the object's position, world frame
//   72-75  the object's turn to its goal, q_object⁻¹ q_goal (w >= 0)
#pragma once
#include <Eigen/Dense>

#include "robot/arm_state.h"
#include "trajectory/plan.h"

namespace davil {

constexpr int kObsDim = 69;      // the paper's observation
constexpr int kGoalObsDim = 7;   // what "Ours + goal" adds
inline int observation_size(bool with_goal) { return kObsDim + (with_goal ? kGoalObsDim : 0); }

void sinusoidal_embedding(double pos, double* out8);

// The observation for state s, with the plan's reference sampled at s.tick * dt; with_goal adds
// the plan's goal (its last phase's end) relative to the object.
void build_observation(const ArmStateView& s, const Plan& plan, double dt, const Vector6d& k_prev, int64_t decision,
                       Eigen::VectorXd* obs, bool with_goal = false);

}  // namespace davil
