// EpisodeMetrics: what one episode is judged by.
//  - tracking_error: the paper's metric, the mean over all T ticks of the episode (grasp stage
//    included, where the object reference is its resting pose) of |p_ref - p_object|, metres;
//  - carry_error: the same mean over the pick and place ticks only (the carry);
//  - end-effector position errors over all T, the worst object error after the grasp,
//    infeasible QP ticks, the largest commanded joint torque, the largest internal force
//    (squeeze or stretch along the hand-to-hand axis at the wrists while the object is held);
//  - dropped: the object more than kDropError from its reference at any tick after the grasp;
//    success: finished, never dropped, and within kSuccessDistance of the goal at the end;
//  - a digest of every torque sent, so two runs can be compared bit for bit.
#pragma once
#include <array>
#include <cstdint>

#include "controller/control_law.h"

namespace davil {

// One tick's object error, the paper's metric before its mean: |p_ref - p_object|, metres (the
// episode's metrics, the per-tick trace and CONTROLLER_STATUS all report this one).
inline double object_error(const PlanSample& ref, const Eigen::Vector3d& object_p) { return (ref.object.pose.p - object_p).norm(); }

// Squeeze (> 0) or stretch (< 0) force between the hands along the axis joining them, N: half
// the difference of the two wrist forces projected on that axis. `wrench` is each wrist's F/T
// reading in its hand frame (force first), as ARM_STATE carries it.
double internal_force(const std::array<Pose, 2>& tool, const std::array<Vector6d, 2>& wrench);
// The smallest distance of any arm joint to its nearer position limit (rad; negative past it).
double joint_limit_margin(const Vector14d& q, const std::array<ArmLimits, 2>& limits);

class EpisodeMetrics {
 public:
  static constexpr double kDropError = 0.15;        // m: object this far from its reference = dropped
  static constexpr double kSuccessDistance = 0.03;  // m: final object position error for success

  void reset();
  // One tick: the references, the true object pose, the internal force at the wrists and the
  // command sent.
  void add(const PlanSample& ref, const Pose& object, double internal_force, const ControlOutput& out);
  void finish(const Pose& object, const Pose& goal);
  // One tick's joints against both arms' limits: the worst excess past a position limit and the
  // worst speed as a share of its limit.
  void add_joints(const Vector14d& q, const Vector14d& qd, const std::array<ArmLimits, 2>& limits);

  double tracking_error() const { return ticks_ ? sum_track_ / double(ticks_) : 0.0; }
  double carry_error() const { return n_carry_ ? sum_carry_ / double(n_carry_) : 0.0; }
  double ee_error(int arm) const { return ticks_ ? sum_ee_[arm] / double(ticks_) : 0.0; }
  double max_object_error() const { return max_err_; }
  double max_abs_torque() const { return max_tau_; }
  double max_internal_force() const { return max_internal_; }
  double final_goal_error() const { return goal_err_; }
  int64_t ticks() const { return ticks_; }
  int64_t carry_ticks() const { return n_carry_; }
  int64_t infeasible_ticks() const { return infeasible_; }
  bool dropped() const { return dropped_; }
  bool finished() const { return finished_; }
  bool success() const { return finished_ && !dropped_ && goal_err_ < kSuccessDistance; }
  uint64_t torque_digest() const { return digest_; }
  double joint_limit_excess() const { return max_q_excess_; }  // rad past the nearer position limit, 0 when none
  double joint_speed_ratio() const { return max_qd_ratio_; }   // max |qd| / qd_max
  // Running sums (the reward of a stretch of ticks is read from their differences).
  double object_error_sum() const { return sum_track_; }
  double ee_error_sum(int arm) const { return sum_ee_[arm]; }
  double internal_force_sum() const { return sum_internal_; }  // |internal force| while held

 private:
  double max_q_excess_ = 0, max_qd_ratio_ = 0;
  double sum_track_ = 0, sum_carry_ = 0, sum_internal_ = 0, max_err_ = 0, goal_err_ = 0, max_tau_ = 0, max_internal_ = 0;
  std::array<double, 2> sum_ee_{};
  int64_t ticks_ = 0, n_carry_ = 0, infeasible_ = 0;
  bool dropped_ = false, finished_ = false;
  uint64_t digest_ = 1469598103934665603ULL;  // FNV-1a offset basis
};

}  // namespace davil
