#include "policy/policy_core.h"

namespace davil {

void PolicyCore::reset(uint64_t episode_seed) {
  rng_.seed(episode_seed ^ kSeedMix);
  k_prev_ = policy_.initial_k();
  decisions_ = 0;
}

PolicyDecision PolicyCore::decide(const ArmStateView& s, const Plan& plan, Eigen::VectorXd* raw_obs) {
  PolicyDecision d = policy_.decide(s, plan, k_prev_, decisions_, rng_, greedy_, raw_obs);
  k_prev_ = d.k;
  ++decisions_;
  return d;
}

}  // namespace davil
