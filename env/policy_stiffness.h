// PolicyStiffness: the learned policy as a StiffnessSource. Every period_ticks() ticks (the
// policy rate) it decides through its PolicyCore (the observation from the state and the plan,
// K for both arms) and holds K until the next decision. What is made of the decisions - the
// reward and the rollout in training - belongs to an observer (DecisionObserver); the source
// keeps only its K trace.
#pragma once
#include <random>
#include <vector>

#include "policy/stiffness_source.h"
#include "env/decision_observer.h"
#include "policy/policy_core.h"

namespace davil {

class PolicyStiffness : public StiffnessSource {
 public:
  // greedy: each axis' most likely bin (evaluation); else sampled with the episode's seed.
  PolicyStiffness(const Policy& policy, bool greedy) : core_(policy, greedy) {}
  // Who sees the decisions of the episodes to come (null: nobody).
  void observe(DecisionObserver* observer) { observer_ = observer; }
  void reset(uint64_t episode_seed) override;
  StiffnessPair at(int64_t) override { return k_; }
  StiffnessPair decide(const ArmStateView& s, const TaskController& controller) override;
  const std::vector<Vector6d>& k_trace() const { return trace_; }  // K per decision
  const std::vector<int64_t>& decision_ticks() const { return ticks_; }
  double inference_us_max() const { return infer_max_us_; }

 private:
  PolicyCore core_;  // the policy, the previous K, the decision counter, the draws
  DecisionObserver* observer_ = nullptr;
  StiffnessPair k_{};
  bool started_ = false;
  Eigen::VectorXd obs_;
  std::vector<Vector6d> trace_;
  std::vector<int64_t> ticks_;
  double infer_max_us_ = 0;
};

}  // namespace davil
