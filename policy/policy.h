// Policy: a trained stiffness policy loaded from its weights file (policy/policy_file.h) and checked
// against this build - the observation size (kObsDim, + kGoalObsDim for its config's
// observe_goal), the action's bin table
// (StiffnessBins::policy()) and the policy rate - so a file from another build is refused with
// the mismatch named. act() normalises a raw observation with the file's statistics and picks
// K: sampled (training) or each axis' most likely bin (evaluation, the server).
#pragma once
#include <array>
#include <random>
#include <string>

#include "policy/decision_clock.h"
#include "policy/observation.h"
#include "policy/policy_file.h"

namespace davil {

struct PolicyDecision {
  std::vector<int> bins;  // per axis
  Vector6d k = Vector6d::Zero();
  double log_prob = 0, value = 0;
  Eigen::VectorXd obs;    // normalised, as the network saw it
};

class Policy {
 public:
  // Throws std::runtime_error naming the file and the mismatch.
  static Policy load(const std::string& path);
  static void check_matches_build(const rl::PolicyFile& f, const std::string& origin);
  explicit Policy(rl::PolicyFile file);
  PolicyDecision act(const Eigen::VectorXd& raw_obs, std::mt19937_64& rng, bool greedy) const;
  // The whole decision for state s: observation (into raw_obs) then act(), then the K in force
  // moved at most step_bins() bins per axis from k_prev toward the drawn bins (d.bins stays the
  // drawn action, d.k is the K in force). In one process and in the policy_server alike.
  PolicyDecision decide(const ArmStateView& s, const Plan& plan, const Vector6d& k_prev, int64_t decision,
                        std::mt19937_64& rng, bool greedy, Eigen::VectorXd* raw_obs) const;
  const DecisionClock& clock() const { return clock_; }
  int period_ticks() const { return int(clock_.period_ticks); }
  int step_bins() const { return step_bins_; }  // 0: no limit
  bool observes_goal() const { return observe_goal_; }  // "Ours + goal"
  void set_step_bins(int bins) { step_bins_ = bins; }  // what-if audits (tools/reward_audit); training uses its config's
  const rl::PolicyFile& file() const { return file_; }
  rl::PolicyFile& file() { return file_; }
  Vector6d initial_k() const;  // the first decision's previous K: the prior bins of this file's set

 private:
  rl::PolicyFile file_;
  DecisionClock clock_;
  double prior_center_ = 1600;  // the config's init_bin_center
  int step_bins_ = 0;           // the config's stiffness_step_bins
  bool observe_goal_ = false;   // the config's observe_goal
};

}  // namespace davil
