// ScoredStiffness: any stiffness source, scored with training's reward as it runs. At each of
// the policy's decision ticks it closes the stretch the last one governed and charges the EMA
// term of the K in force, in the order RolloutRecorder scores a learned policy's decisions, so
// a constant K and a policy get the same return for the same K trace. It answers "which of
// these would PPO's objective prefer?" (tools/reward_audit).
#pragma once
#include "policy/decision_clock.h"
#include "policy/stiffness_source.h"
#include "env/reward.h"

namespace davil {

class ScoredStiffness : public StiffnessSource {
 public:
  // inner is not owned; clock: the policy's decisions, whose stretches the reward scores.
  ScoredStiffness(StiffnessSource& inner, const RewardConfig& reward, const DecisionClock& clock)
      : inner_(inner), reward_(reward, int(clock.period_ticks)), clock_(clock) {}
  void reset(uint64_t episode_seed) override;
  StiffnessPair at(int64_t tick) override { return inner_.at(tick); }
  StiffnessPair decide(const ArmStateView& s, const TaskController& controller) override;
  // After the episode: the last stretch and the end terms.
  void finish(const EpisodeMetrics& m) { reward_.finish(m); }
  const RewardTerms& reward() const { return reward_.sum(); }

 private:
  StiffnessSource& inner_;
  RewardTracker reward_;
  DecisionClock clock_;
  bool started_ = false;
};

}  // namespace davil
