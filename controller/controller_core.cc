#include "controller/controller_core.h"

#include <stdexcept>
#include <string>

#include "node/sender_time.h"
#include "robot/limits.h"

namespace davil {

ControllerCore::ControllerCore(const DualArmModel& model, const ControllerCoreConfig& config) : model_(model), cfg_(config) {
  if (!hold()) {
    TaskControllerConfig c = config.controller;
    c.law = mode_name(config.mode);
    ctl_.emplace(model_, c);
  }
  k_ = {config.default_k, config.default_k};
}

StiffnessVerdict ControllerCore::offer_stiffness(const StiffnessDecision& d, const StateKey* head) {
  for (int a = 0; a < 2; ++a)
    if (stiffness_fault(d.k[a])) return StiffnessVerdict::kOutOfRange;
  if (d.episode < episode_) return StiffnessVerdict::kLate;
  // Decisions only advance: an older or repeated one (a replay, a copy) is dropped.
  if (d.episode < k_episode_ || (d.episode == k_episode_ && d.state_tick <= k_tick_) || !supersedes(d.utime, k_utime_))
    return StiffnessVerdict::kNotNewer;
  if (head && (d.episode > head->episode + 1 || (d.episode == head->episode && d.state_tick > head->tick + kAheadTicks) ||
               (d.episode > head->episode && d.state_tick > kAheadTicks)))
    return StiffnessVerdict::kAhead;
  k_ = d.k;
  k_episode_ = d.episode;
  k_tick_ = d.state_tick;
  k_utime_ = d.utime;
  return StiffnessVerdict::kApplied;
}

void ControllerCore::begin(int64_t episode, const ArmStateView& v) {
  if (started_ && episode == episode_) return;
  if (ctl_) {
    const Plan* plan = plans_.find(episode);
    if (!plan) throw std::out_of_range("no plan for episode " + std::to_string(episode) + " (check ready_for first)");
    ctl_->start(*plan, v);
  }
  episode_ = episode;
  tick_ = v.tick - 1;  // nothing missed before the first state
  started_ = true;
}

void ControllerCore::tick(int64_t episode, const ArmStateView& v, const DriverReport& driver, ControlOutput* out) {
  begin(episode, v);
  const int64_t missed = v.tick - tick_ - 1;
  tick_ = v.tick;
  if (hold()) {
    hold_tick(v, driver, out);
    return;
  }
  if (missed > kStaleTicks) ctl_->resume_after_outage(v.tick);  // the driver has held the arms meanwhile
  ctl_->step(v, k_, out);
}

void ControllerCore::hold_tick(const ArmStateView& v, const DriverReport& d, ControlOutput* out) {
  out->tau = model_.bias(v.q, v.qd, v.finger_width);
  out->finger_width = v.finger_width;
  out->finger_force = {kMaxGripForce, kMaxGripForce};
  if (!have_first_) {
    q0_ = v.q;
    t0_ = d.sim_time;
    have_first_ = true;
  }
  last_q_ = v.q;
  last_time_ = d.sim_time;
  if (v.tick > 2 && d.fallback) ++hold_fallback_ticks_;
  hold_applied_ = d.commands_applied;
  hold_rejected_ = d.commands_rejected;
  hold_ticks_ = v.tick;
  if (cfg_.hold_duration_s > 0 && d.sim_time - t0_ >= cfg_.hold_duration_s - 1e-9) finished_ = true;
}

ControllerCore::HoldReport ControllerCore::hold_report() const {
  HoldReport r;
  r.held = have_first_;
  if (!have_first_) return r;
  r.drift_rad = (last_q_ - q0_).cwiseAbs().maxCoeff();
  r.seconds = last_time_ - t0_;
  r.ticks = hold_ticks_;
  r.applied = hold_applied_;
  r.rejected = hold_rejected_;
  r.fallback_ticks = hold_fallback_ticks_;
  return r;
}

}  // namespace davil
