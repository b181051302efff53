#include "policy/policy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot/stiffness_bins.h"
#include "policy/train_config.h"

namespace davil {

Vector6d Policy::initial_k() const {
  Vector6d k;
  for (int a = 0; a < 6; ++a)
    k[a] = file_.bin_values[a][size_t(StiffnessBins::prior_index(file_.bin_values[a], a, prior_center_))];
  return k;
}

void Policy::check_matches_build(const rl::PolicyFile& f, const std::string& origin) {
  auto bad = [&](const std::string& why) { throw std::runtime_error("policy file '" + origin + "' does not match this build: " + why); };
  bool goal = false;
  try {
    goal = TrainConfig::parse(f.config_text, "its config").observe_goal != 0;
  } catch (const std::exception& e) {
    bad(e.what());
  }
  if (f.shape.obs_dim != observation_size(goal))
    bad("observation size " + std::to_string(f.shape.obs_dim) + ", this build's is " +
        std::to_string(observation_size(goal)) + (goal ? " (with the goal)" : ""));
  if (f.bin_values.size() != 6) bad(std::to_string(f.bin_values.size()) + " action axes, this build has 6");
  std::array<std::vector<double>, 6> values;
  for (int a = 0; a < 6; ++a) values[a] = f.bin_values[a];
  if (!StiffnessBins::known(values))
    bad("its stiffness bins are neither StiffnessBins::first() (to 25600 N/m) nor StiffnessBins::policy() (to 100000 N/m)");
  if (!(f.rate_hz >= 20 && f.rate_hz <= 50)) bad("policy rate " + std::to_string(f.rate_hz) + " Hz is outside 20..50 Hz");
  if (std::abs(1000.0 / f.rate_hz - std::round(1000.0 / f.rate_hz)) > 1e-9)
    bad("policy rate " + std::to_string(f.rate_hz) + " Hz is not a whole number of 1 ms ticks");
}

Policy Policy::load(const std::string& path) {
  rl::PolicyFile f = rl::load_policy_file(path);
  check_matches_build(f, path);
  return Policy(std::move(f));
}

Policy::Policy(rl::PolicyFile file) : file_(std::move(file)) {
  clock_ = DecisionClock::at_rate(file_.rate_hz);  // a whole number of ticks: check_matches_build
  const TrainConfig cfg = TrainConfig::parse(file_.config_text, "the config in the policy file");
  file_.norm.clip = cfg.obs_clip;
  prior_center_ = cfg.init_bin_center;
  step_bins_ = cfg.stiffness_step_bins;
  observe_goal_ = cfg.observe_goal != 0;
}

PolicyDecision Policy::decide(const ArmStateView& s, const Plan& plan, const Vector6d& k_prev, int64_t decision,
                              std::mt19937_64& rng, bool greedy, Eigen::VectorXd* raw_obs) const {
  build_observation(s, plan, 0.001, k_prev, decision, raw_obs, observe_goal_);
  PolicyDecision d = act(*raw_obs, rng, greedy);
  if (step_bins_ > 0)
    for (int a = 0; a < 6; ++a) {
      const std::vector<double>& v = file_.bin_values[a];
      const int from = StiffnessBins::nearest(v, k_prev[a]);  // k_prev is one of this file's bins
      d.k[a] = v[size_t(std::clamp(d.bins[a], from - step_bins_, from + step_bins_))];
    }
  return d;
}

PolicyDecision Policy::act(const Eigen::VectorXd& raw_obs, std::mt19937_64& rng, bool greedy) const {
  PolicyDecision d;
  file_.norm.normalize(raw_obs, &d.obs);
  rl::Decision n = file_.net.act(d.obs, rng, greedy, !greedy);  // a greedy decision needs no value
  d.bins = n.action;
  d.log_prob = n.log_prob;
  d.value = n.value;
  for (int a = 0; a < 6; ++a) d.k[a] = file_.bin_values[a][d.bins[a]];
  return d;
}

}  // namespace davil
