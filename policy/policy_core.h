// PolicyCore: a learned policy with its per-episode state - the previous K (an input of the
// next observation), the decision counter and the episode's random draws - behind one decision
// path. The in-process runner's stiffness source (PolicyStiffness) and the policy_server
// (PolicyNode) both decide through it, so they seed and count alike by construction.
#pragma once
#include <random>

#include "policy/policy.h"

namespace davil {

class PolicyCore {
 public:
  // greedy: each axis' most likely bin (evaluation, the policy_server); else sampled.
  PolicyCore(const Policy& policy, bool greedy) : policy_(policy), greedy_(greedy) { reset(0); }
  // A new episode: the draws seeded from its seed (one rule: seed ^ kSeedMix), the previous K
  // back to the policy's initial K, no decision yet.
  void reset(uint64_t episode_seed);
  // Joining an episode part way (a restarted policy_server): the decisions made before `tick`
  // counted as the in-process run counts them, and the K in force (the controller's, which held
  // it while no policy decided) as the previous K, snapped to this policy's nearest bins.
  void rejoin(int64_t tick, const Vector6d& k_in_force);
  // Whether `tick` is a decision tick (the policy's DecisionClock).
  bool due(int64_t tick) const { return policy_.clock().due(tick); }
  // The decision for state s under plan; raw_obs receives the observation as built.
  PolicyDecision decide(const ArmStateView& s, const Plan& plan, Eigen::VectorXd* raw_obs);
  const Vector6d& k_prev() const { return k_prev_; }
  int64_t decisions() const { return decisions_; }
  const Policy& policy() const { return policy_; }

  static constexpr uint64_t kSeedMix = 0x9e3779b97f4a7c15ULL;

 private:
  Policy policy_;
  bool greedy_;
  std::mt19937_64 rng_;
  Vector6d k_prev_;
  int64_t decisions_ = 0;
};

}  // namespace davil
