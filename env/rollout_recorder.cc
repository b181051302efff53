#include "env/rollout_recorder.h"

namespace davil {

void RolloutRecorder::start(const TaskController& ctl) {
  reward_.reset(ctl.plan().phases.back().end);
  decisions_ = 0;
}

void RolloutRecorder::decided(const ArmStateView& s, const TaskController& ctl, const PolicyDecision& d, const Eigen::VectorXd& raw_obs) {
  // The ticks the previous decision governed end here: their reward belongs to it.
  const RewardTerms past = reward_.stretch(ctl.metrics(), s.object);
  if (rollout_ && decisions_ > 0) rollout_->reward.back() += past.total();
  const double ema = reward_.ema_penalty(d.k);
  if (rollout_) {
    rollout_->obs.push_back(d.obs);
    rollout_->action.push_back(d.bins);
    rollout_->log_prob.push_back(d.log_prob);
    rollout_->value.push_back(d.value);
    rollout_->reward.push_back(-ema);
    rollout_->last.push_back(false);
  }
  if (raw_) raw_->push_back(raw_obs);
  ++decisions_;
}

void RolloutRecorder::finish(const EpisodeMetrics& m) {
  const RewardTerms t = reward_.finish(m);
  if (rollout_ && decisions_ > 0) {
    rollout_->reward.back() += t.total();
    rollout_->last.back() = true;
  }
}

}  // namespace davil
