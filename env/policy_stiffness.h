// PolicyStiffness: the learned policy as a StiffnessSource. Every period_ticks() ticks (the
// policy rate) it builds the observation from the state and the plan, picks K for both arms
// and holds it until the next decision; it scores the episode with the reward as it goes. For
// training it records each decision (normalised observation, action, log-probability, value,
// reward) into a Rollout.
#pragma once
#include <random>
#include <vector>

#include "controller/stiffness_source.h"
#include "policy/policy_core.h"
#include "env/reward.h"
#include "rl/ppo.h"

namespace davil {

class PolicyStiffness : public StiffnessSource {
 public:
  // greedy: each axis' most likely bin (evaluation); else sampled with the episode's seed.
  PolicyStiffness(const Policy& policy, bool greedy, const RewardConfig& reward);
  // Record decisions into rollout (normalised observations) and raw (as built), or stop (null).
  void record_into(rl::Rollout* rollout, std::vector<Eigen::VectorXd>* raw) {
    record_ = rollout;
    raw_ = raw;
  }
  void reset(uint64_t episode_seed) override;
  StiffnessPair at(int64_t) override { return k_; }
  StiffnessPair decide(const ArmStateView& s, const TaskController& controller) override;
  // After the episode: the last decision's reward and the end terms.
  void finish(const EpisodeMetrics& m);
  const RewardTerms& reward() const { return reward_.sum(); }
  const std::vector<Vector6d>& k_trace() const { return trace_; }  // K per decision
  const std::vector<int64_t>& decision_ticks() const { return ticks_; }
  double inference_us_max() const { return infer_max_us_; }

 private:
  PolicyCore core_;  // the policy, the previous K, the decision counter, the draws
  RewardConfig reward_cfg_;
  RewardTracker reward_;
  rl::Rollout* record_ = nullptr;
  std::vector<Eigen::VectorXd>* raw_ = nullptr;
  StiffnessPair k_{};
  bool started_ = false;
  Eigen::VectorXd obs_;
  std::vector<Vector6d> trace_;
  std::vector<int64_t> ticks_;
  double infer_max_us_ = 0;
};

}  // namespace davil
