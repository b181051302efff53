// EpisodeMetrics: the paper's object tracking error (mean over the pick and place stages of
// |x_ref - x_actual|, position, metres) plus what users of such a system check: end-effector
// errors, the worst object error, infeasible QP ticks, whether the object was dropped, success
// (placed within kSuccessDistance of the goal and never dropped) and a digest of every torque
// sent, so two runs can be compared bit for bit.
#pragma once
#include <array>
#include <cstdint>

#include "controller/control_law.h"

namespace davil {

class EpisodeMetrics {
 public:
  static constexpr double kDropError = 0.15;        // m: object this far from its reference = dropped
  static constexpr double kSuccessDistance = 0.03;  // m: final object position error for success

  void reset();
  void add(const PlanSample& ref, const Pose& object, const ControlOutput& out);
  void finish(const Pose& object, const Pose& goal);

  double tracking_error() const { return n_track_ ? sum_track_ / double(n_track_) : 0.0; }
  double ee_error(int arm) const { return n_track_ ? sum_ee_[arm] / double(n_track_) : 0.0; }
  double max_object_error() const { return max_err_; }
  double final_goal_error() const { return goal_err_; }
  int64_t ticks() const { return ticks_; }
  int64_t tracked_ticks() const { return n_track_; }
  int64_t infeasible_ticks() const { return infeasible_; }
  bool dropped() const { return dropped_; }
  bool finished() const { return finished_; }
  bool success() const { return finished_ && !dropped_ && goal_err_ < kSuccessDistance; }
  uint64_t torque_digest() const { return digest_; }

 private:
  double sum_track_ = 0, max_err_ = 0, goal_err_ = 0;
  std::array<double, 2> sum_ee_{};
  int64_t n_track_ = 0, ticks_ = 0, infeasible_ = 0;
  bool dropped_ = false, finished_ = false;
  uint64_t digest_ = 1469598103934665603ULL;  // FNV-1a offset basis
};

}  // namespace davil
