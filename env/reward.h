// RewardTracker: the paper's dense reward (§III-A), term by term from RewardConfig. A
// decision's reward is its EMA term (does the chosen K leave the moving average of past K?)
// plus, once the next decision (or the end) comes, the tracking, progress, infeasibility and
// internal-force terms of the ticks it governed - read from the episode metrics' running sums,
// so the reward sees exactly what the metric sees. The end adds the goal bonus or the drop
// penalty.
#pragma once
#include "controller/episode_metrics.h"
#include "policy/train_config.h"

namespace davil {

struct RewardTerms {
  double object = 0, ee = 0, progress = 0, infeasible = 0, internal = 0, ema = 0, goal = 0, drop = 0;
  double total() const { return object + ee + progress - infeasible - internal - ema + goal - drop; }
  RewardTerms& operator+=(const RewardTerms& o);
};

class RewardTracker {
 public:
  RewardTracker() = default;
  RewardTracker(const RewardConfig& cfg, int period_ticks) : cfg_(cfg), period_(period_ticks) {}
  void reset(const Pose& goal);
  // The EMA term of choosing K (ln K per axis), then the EMA update.
  double ema_penalty(const Vector6d& k);
  // The terms of the ticks since the previous call (zero the first time); object = true pose now.
  RewardTerms stretch(const EpisodeMetrics& m, const Pose& object);
  // The last stretch and the end terms; the object's distance to the goal from the metrics
  // when the episode finished (none when it was cut at a drop).
  RewardTerms finish(const EpisodeMetrics& m);
  const RewardTerms& sum() const { return sum_; }

 private:
  RewardTerms stretch_terms(const EpisodeMetrics& m, double goal_distance);
  RewardConfig cfg_;
  int period_ = 50;
  Pose goal_;
  bool have_ema_ = false, have_mark_ = false;
  Vector6d ema_ = Vector6d::Zero();
  int64_t ticks_ = 0, infeasible_ = 0;
  double obj_sum_ = 0, ee_sum_ = 0, internal_sum_ = 0, goal_distance_ = 0;
  RewardTerms sum_;
};

}  // namespace davil
