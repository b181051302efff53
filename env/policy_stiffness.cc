#include "env/policy_stiffness.h"

#include <chrono>

#include "controller/task_controller.h"

namespace davil {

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
    if (observer_) observer_->start(ctl);
    started_ = true;
  }
  if (!core_.due(s.tick)) return k_;
  auto t0 = std::chrono::steady_clock::now();
  PolicyDecision d = core_.decide(s, ctl.plan(), &obs_);
  infer_max_us_ = std::max(infer_max_us_, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  if (observer_) observer_->decided(s, ctl, d, obs_);
  k_ = {d.k, d.k};
  trace_.push_back(d.k);
  ticks_.push_back(s.tick);
  return k_;
}

}  // namespace davil
