#include "controller/episode_metrics.h"

#include <cstring>

namespace davil {

void EpisodeMetrics::reset() { *this = EpisodeMetrics(); }

void EpisodeMetrics::add(const PlanSample& ref, const Pose& object, const ControlOutput& out) {
  ++ticks_;
  if (out.qp_status == 1) ++infeasible_;
  unsigned char bytes[14 * sizeof(double)];
  std::memcpy(bytes, out.tau.data(), sizeof(bytes));
  for (unsigned char b : bytes) digest_ = (digest_ ^ b) * 1099511628211ULL;
  if (ref.stage < kPick) return;
  double err = (ref.object.pose.p - object.p).norm();
  max_err_ = std::max(max_err_, err);
  if (err > kDropError) dropped_ = true;
  if (ref.stage == kPick || ref.stage == kPlace) {
    sum_track_ += err;
    for (int a = 0; a < 2; ++a) sum_ee_[a] += out.ee_error[a].head<3>().norm();
    ++n_track_;
  }
}

void EpisodeMetrics::finish(const Pose& object, const Pose& goal) {
  finished_ = true;
  goal_err_ = (object.p - goal.p).norm();
}

}  // namespace davil
