#include "env/policy_stiffness.h"

#include <chrono>

#include "controller/task_controller.h"

namespace davil {

PolicyStiffness::PolicyStiffness(const Policy& policy, bool greedy, const RewardConfig& reward)
    : core_(policy, greedy), reward_cfg_(reward), reward_(reward, policy.period_ticks()) {}

void PolicyStiffness::reset(uint64_t episode_seed) {
  core_.reset(episode_seed);
  k_ = {core_.k_prev(), core_.k_prev()};
  started_ = false;
  trace_.clear();
  ticks_.clear();
  infer_max_us_ = 0;
}

StiffnessPair PolicyStiffness::decide(const ArmStateView& s, const TaskController& ctl) {
  if (!started_) {
    reward_.reset(ctl.plan().phases.back().end);
    started_ = true;
  }
  if (!core_.due(s.tick)) return k_;
  // The ticks the previous decision governed end here: their reward belongs to it.
  RewardTerms past = reward_.stretch(ctl.metrics(), s.object);
  if (record_ && core_.decisions() > 0) record_->reward.back() += past.total();
  auto t0 = std::chrono::steady_clock::now();
  PolicyDecision d = core_.decide(s, ctl.plan(), &obs_);
  infer_max_us_ = std::max(infer_max_us_, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  double ema = reward_.ema_penalty(d.k);
  if (record_) {
    record_->obs.push_back(d.obs);
    record_->action.push_back(d.bins);
    record_->log_prob.push_back(d.log_prob);
    record_->value.push_back(d.value);
    record_->reward.push_back(-ema);
    record_->last.push_back(false);
  }
  if (raw_) raw_->push_back(obs_);
  k_ = {d.k, d.k};
  trace_.push_back(d.k);
  ticks_.push_back(s.tick);
  return k_;
}

void PolicyStiffness::finish(const EpisodeMetrics& m) {
  RewardTerms t = reward_.finish(m);
  if (record_ && core_.decisions() > 0) {
    record_->reward.back() += t.total();
    record_->last.back() = true;
  }
}

}  // namespace davil
