#include "policy/policy_core.h"

#include "robot/stiffness_bins.h"

namespace davil {

void PolicyCore::reset(uint64_t episode_seed) {
  rng_.seed(episode_seed ^ kSeedMix);
  k_prev_ = policy_.initial_k();
  decisions_ = 0;
}

void PolicyCore::rejoin(int64_t tick, const Vector6d& k_in_force) {
  decisions_ = policy_.clock().decisions_before(tick);
  for (int a = 0; a < 6; ++a) {
    const std::vector<double>& v = policy_.file().bin_values[a];
    k_prev_[a] = v[size_t(StiffnessBins::nearest(v, k_in_force[a]))];
  }
}

PolicyDecision PolicyCore::decide(const ArmStateView& s, const Plan& plan, Eigen::VectorXd* raw_obs) {
  PolicyDecision d = policy_.decide(s, plan, k_prev_, decisions_, rng_, greedy_, raw_obs);
  k_prev_ = d.k;
  ++decisions_;
  return d;
}

}  // namespace davil
