#include "controller/episode_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <cstring>

namespace davil {

double internal_force(const std::array<Pose, 2>& tool, const std::array<Vector6d, 2>& wrench) {
  Eigen::Vector3d axis = tool[1].p - tool[0].p;  // left hand -> right hand
  double len = axis.norm();
  if (!(len > 1e-6)) return 0.0;
  axis /= len;
  // MuJoCo's force sensor gives the force the hand exerts on the wrist (child on parent) in the
  // hand frame. Squeezing pushes the left hand toward the right (+axis) and the right hand
  // toward the left: the hands then press back on their wrists along -axis and +axis.
  Eigen::Vector3d fl = tool[0].q * Eigen::Vector3d(wrench[0].head<3>());
  Eigen::Vector3d fr = tool[1].q * Eigen::Vector3d(wrench[1].head<3>());
  return 0.5 * (fr - fl).dot(axis);
}

double joint_limit_margin(const Vector14d& q, const std::array<ArmLimits, 2>& limits) {
  double margin = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < 7; ++j)
      margin = std::min({margin, q[7 * a + j] - limits[a].q_min[j], limits[a].q_max[j] - q[7 * a + j]});
  return margin;
}

void EpisodeMetrics::reset() { *this = EpisodeMetrics(); }

void EpisodeMetrics::add_joints(const Vector14d& q, const Vector14d& qd, const std::array<ArmLimits, 2>& limits) {
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < 7; ++j) {
      const ArmLimits& l = limits[a];
      const double x = q[7 * a + j];
      max_q_excess_ = std::max({max_q_excess_, l.q_min[j] - x, x - l.q_max[j]});
      max_qd_ratio_ = std::max(max_qd_ratio_, std::abs(qd[7 * a + j]) / l.qd_max[j]);
    }
}

void EpisodeMetrics::add(const PlanSample& ref, const Pose& object, double internal, const ControlOutput& out) {
  ++ticks_;
  if (out.qp_status > 0) ++infeasible_;  // infeasible, or the hand distance still exceeded
  unsigned char bytes[14 * sizeof(double)];
  std::memcpy(bytes, out.tau.data(), sizeof(bytes));
  for (unsigned char b : bytes) digest_ = (digest_ ^ b) * 1099511628211ULL;
  max_tau_ = std::max(max_tau_, out.tau.cwiseAbs().maxCoeff());
  double err = object_error(ref, object.p);
  sum_track_ += err;
  for (int a = 0; a < 2; ++a) sum_ee_[a] += out.ee_error[a].head<3>().norm();
  if (ref.stage < kPick) return;
  max_err_ = std::max(max_err_, err);
  if (err > kDropError) dropped_ = true;
  if (std::isfinite(internal)) {
    max_internal_ = std::max(max_internal_, std::abs(internal));
    sum_internal_ += std::abs(internal);
  }
  if (ref.stage == kPick || ref.stage == kPlace) {
    sum_carry_ += err;
    ++n_carry_;
  }
}

void EpisodeMetrics::finish(const Pose& object, const Pose& goal) {
  finished_ = true;
  goal_err_ = (object.p - goal.p).norm();
}

}  // namespace davil
