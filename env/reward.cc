#include "env/reward.h"

#include <algorithm>
#include <cmath>

namespace davil {

RewardTerms& RewardTerms::operator+=(const RewardTerms& o) {
  object += o.object;
  ee += o.ee;
  progress += o.progress;
  infeasible += o.infeasible;
  internal += o.internal;
  ema += o.ema;
  goal += o.goal;
  drop += o.drop;
  return *this;
}

void RewardTracker::reset(const Pose& goal) {
  goal_ = goal;
  have_ema_ = have_mark_ = false;
  sum_ = RewardTerms();
}

double RewardTracker::ema_penalty(const Vector6d& k) {
  Vector6d lk = k.array().log();
  double pen = 0;
  if (!have_ema_) {
    ema_ = lk;
    have_ema_ = true;
  } else {
    for (int i = 0; i < 6; ++i)
      if (std::abs(lk[i] - ema_[i]) > cfg_.ema_threshold) pen += cfg_.w_ema / 6;
    ema_ = cfg_.ema_alpha * ema_ + (1 - cfg_.ema_alpha) * lk;
  }
  sum_.ema += pen;
  return pen;
}

RewardTerms RewardTracker::stretch_terms(const EpisodeMetrics& m, double goal_distance) {
  RewardTerms t;
  const int64_t n = m.ticks() - ticks_;
  if (have_mark_ && n > 0) {
    const double share = double(n) / double(period_);
    const double e_obj = (m.object_error_sum() - obj_sum_) / double(n);
    const double e_ee = (m.ee_error_sum(0) + m.ee_error_sum(1) - ee_sum_) / double(2 * n);
    if (cfg_.tracking_log_scale > 0) {
      t.object = share * cfg_.w_object * std::log(cfg_.tracking_log_scale / std::max(e_obj, 1e-4));
      t.ee = share * cfg_.w_ee * std::log(cfg_.tracking_log_scale / std::max(e_ee, 1e-4));
    } else {
      t.object = share * cfg_.w_object * std::exp(-e_obj / cfg_.object_scale);
      t.ee = share * cfg_.w_ee * std::exp(-e_ee / cfg_.ee_scale);
    }
    t.infeasible = cfg_.w_infeasible * double(m.infeasible_ticks() - infeasible_) / double(period_);
    t.internal = share * cfg_.w_internal * (m.internal_force_sum() - internal_sum_) / double(n) / cfg_.internal_scale;
    if (std::isfinite(goal_distance)) t.progress = cfg_.w_progress * (goal_distance_ - goal_distance) / 0.1;
  }
  have_mark_ = true;
  ticks_ = m.ticks();
  infeasible_ = m.infeasible_ticks();
  obj_sum_ = m.object_error_sum();
  ee_sum_ = m.ee_error_sum(0) + m.ee_error_sum(1);
  internal_sum_ = m.internal_force_sum();
  if (std::isfinite(goal_distance)) goal_distance_ = goal_distance;
  sum_ += t;
  return t;
}

RewardTerms RewardTracker::stretch(const EpisodeMetrics& m, const Pose& object) {
  return stretch_terms(m, (object.p - goal_.p).norm());
}

RewardTerms RewardTracker::finish(const EpisodeMetrics& m) {
  RewardTerms t = stretch_terms(m, m.finished() ? m.final_goal_error() : NAN);
  RewardTerms end;
  if (m.success()) end.goal = cfg_.w_goal;
  if (m.dropped()) end.drop = cfg_.w_drop;
  sum_ += end;
  t += end;
  return t;
}

}  // namespace davil
