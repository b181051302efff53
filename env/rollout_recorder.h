// RolloutRecorder: training's observer of a policy's decisions (DecisionObserver). It scores the
// episode with the reward as it goes - the ticks a decision governed are its reward, plus the
// EMA term of the K it chose, and the end terms go to the last - and records each decision
// (normalised observation, action, log-probability, value, reward) into a Rollout, and the
// observations as built into raw (the normaliser's update).
#pragma once
#include <vector>

#include "env/decision_observer.h"
#include "env/reward.h"
#include "rl/ppo.h"

namespace davil {

class RolloutRecorder : public DecisionObserver {
 public:
  // rollout and raw may be null (score only).
  RolloutRecorder(const RewardConfig& reward, int period_ticks, rl::Rollout* rollout, std::vector<Eigen::VectorXd>* raw)
      : reward_(reward, period_ticks), rollout_(rollout), raw_(raw) {}
  void start(const TaskController& ctl) override;
  void decided(const ArmStateView& s, const TaskController& ctl, const PolicyDecision& d, const Eigen::VectorXd& raw_obs) override;
  // After the episode: the last decision's reward and the end terms.
  void finish(const EpisodeMetrics& m);
  const RewardTerms& reward() const { return reward_.sum(); }

 private:
  RewardTracker reward_;
  rl::Rollout* rollout_;
  std::vector<Eigen::VectorXd>* raw_;
  int64_t decisions_ = 0;
};

}  // namespace davil
