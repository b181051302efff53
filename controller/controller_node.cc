#include "controller/controller_node.h"

#include "node/arm_state_msg.h"

#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/torque_command_t.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "controller/controller_core.h"
#include "node/state_stream.h"
#include "controller/status_msg.h"
#include "node/bus.h"
#include "node/run_id.h"
#include "node/sender_time.h"
#include "node/health.h"
#include "node/histogram.h"
#include "node/stats.h"
#include "trajectory/plan_msg.h"

namespace davil {

namespace {

ControllerCoreConfig core_config(const ControllerNodeOptions& o) {
  ControllerCoreConfig c;
  c.mode = o.mode;
  c.controller.solver = o.solver;
  c.controller.qp.limit_rows = o.limit_rows;
  c.controller.qp.task_space = o.task_space;
  c.controller.tank.enabled = o.stiffness_tank;
  c.controller.posture = o.posture;
  c.controller.load_feedforward = o.load_feedforward;
  c.controller.loop_delay_ticks = o.loop_delay_ticks;
  c.controller.bandwidth_max = o.bandwidth_max;
  c.default_k = o.default_k;
  c.hold_duration_s = o.duration_s;
  return c;
}

class ControllerNode : public LcmNode {
 public:
  explicit ControllerNode(const ControllerNodeOptions& o)
      : opt_(o), run_(o.run_id), lcm_(o.lcm_url), health_(lcm_, "controller"), core_(model_, core_config(o)) {
    require_good(lcm_, o.lcm_url);
    if (!o.fast_url.empty()) {
      fast_owned_ = std::make_unique<lcm::LCM>(o.fast_url);
      require_good(*fast_owned_, o.fast_url);
      fast_ = fast_owned_.get();
    }
    subs_.add(*fast_, channel::kArmState, this, &ControllerNode::on_state);
    subs_.add(lcm_, channel::kPlan, this, &ControllerNode::on_plan);
    subs_.add(lcm_, channel::kStiffness, this, &ControllerNode::on_stiffness);
    health_.watch(&subs_);
    cmd_.num_joints = 14;
    cmd_.tau.resize(14);
  }

  int run(const std::atomic<bool>& stop) override {
    int64_t last_state = monotonic_us();
    while (!stop && !core_.finished()) {
      if (handle_either(lcm_, *fast_, 10000)) last_state = std::max(last_state, last_state_us_);
      if (pending_) {  // re-checks the stiffness deadline while nothing arrives
        arm_state_t s = *pending_;
        try_answer(s, pending_key_);
      }
      if (health_.due() && compute_.count() > 0) {  // compute time per command over the last 100 ms
        health_.msg().latency_p50_us = compute_.percentile(0.5);
        health_.msg().latency_p99_us = compute_.percentile(0.99);
        health_.msg().latency_max_us = compute_.max();
        compute_.clear();
      }
      health_.msg().run_id = run_.id();
      health_.msg().foreign_messages = run_.rejected();
      health_.msg().replayed_messages = stream_.replayed() + stream_.stale() + stale_stiffness_;
      if (health_.due() && stream_.stale() + stream_.implausible() > reported_dropped_) {
        reported_dropped_ = stream_.stale() + stream_.implausible();
        char b[240];
        std::snprintf(b, sizeof b, "ARM_STATE dropped: %lld replayed or republished, %lld stale, %lld ahead of the publisher's clock, %lld contradicting",
                      (long long)stream_.replayed(), (long long)stream_.stale(), (long long)stream_.implausible(), (long long)stream_.contradicting());
        health_.warn(b);
      }
      health_.tick(core_.last_tick());
      if (opt_.state_timeout_ms > 0 && monotonic_us() - last_state > opt_.state_timeout_ms * 1000) {
        std::fprintf(stderr, "controller: no ARM_STATE for %lld ms\n", (long long)opt_.state_timeout_ms);
        return 3;
      }
    }
    if (run_compute_.count() > 0)
      std::fprintf(stderr,
                   "controller: compute per command over %llu commands: p50 %.0f us, p99 %.0f us, p99.9 %.0f us, max %.0f us "
                   "(of which the control law: p50 %.0f us, p99 %.0f us; the rest is the TORQUE_CMD publish)\n",
                   (unsigned long long)run_compute_.count(), run_compute_.percentile(0.5), run_compute_.percentile(0.99),
                   run_compute_.percentile(0.999), run_compute_.max(), run_law_.percentile(0.5), run_law_.percentile(0.99));
    if (stream_.stale() + stream_.implausible() + stream_.contradicting() > 0)
      std::fprintf(stderr, "controller: ARM_STATE dropped: %lld replayed or republished, %lld stale, %lld ahead of the publisher's clock, %lld contradicting\n",
                   (long long)stream_.replayed(), (long long)stream_.stale(), (long long)stream_.implausible(), (long long)stream_.contradicting());
    if (resent_ > 0)
      std::fprintf(stderr, "controller: %lld TORQUE_CMD sent again for a state sent again (a lockstep republish after a lost answer, or a copy)\n", (long long)resent_);
    // A decision handled before its own state (both buses ready at once) has no arrival to
    // measure from, so the latency covers the decisions that came after their state.
    if (run_decision_.count() > 0)
      std::fprintf(stderr,
                   "controller: policy decisions: %lld applied; state to its STIFFNESS over %llu of them: p50 %.0f us, p99 %.0f us, "
                   "max %.0f us\n",
                   (long long)decisions_applied_, (unsigned long long)run_decision_.count(), run_decision_.percentile(0.5),
                   run_decision_.percentile(0.99), run_decision_.max());
    const ControllerCore::HoldReport h = core_.hold_report();
    if (h.held) {
      std::printf("joint drift: %.3e rad (max over 14 joints after %.3f s)\n", h.drift_rad, h.seconds);
      std::printf("driver: %lld of %lld ticks applied our command, %lld rejected, %lld in fallback\n", (long long)h.applied,
                  (long long)h.ticks, (long long)h.rejected, (long long)h.fallback_ticks);
    }
    return 0;
  }

  void deliver(const std::string& channel, const void* data, int size) override {
    subs_.deliver(channel, data, size);
    drain(lcm_);
    if (fast_ != &lcm_) drain(*fast_);
  }

 private:
  // Messages of another run (a second group on this URL, a replayed log) are counted, never used.
  bool ours(int64_t run_id) { return run_.accept(run_id, "controller"); }

  // One plan per episode, the first that arrives (the trajectory republishes the same plan at
  // 2 Hz; a replay or a copy is dropped). Plans of several episodes are kept, so a corrupted
  // copy naming another episode cannot take the running one's plan away.
  void on_plan(const lcm::ReceiveBuffer*, const std::string&, const plan_t* m) {
    if (!ours(m->run_id)) return;
    if (core_.started() && m->episode <= core_.episode()) return;  // a repeat or a late one
    try {
      if (!core_.add_plan(m->episode, from_msg(*m), m->utime)) return;  // a copy (controller_core.h)
      health_.ok();
    } catch (const std::exception& e) {
      health_.warn(std::string("plan rejected: ") + e.what());
      if (++rejected_plans_ <= 10 || rejected_plans_ % 1000 == 0)
        std::fprintf(stderr, "controller: plan for episode %lld rejected: %s (%lld so far)\n", (long long)m->episode, e.what(),
                     (long long)rejected_plans_);
      return;
    }
    if (pending_ && pending_->episode == m->episode) {
      arm_state_t s = *pending_;
      try_answer(s, pending_key_);
    }
  }

  void on_stiffness(const lcm::ReceiveBuffer*, const std::string&, const stiffness_t* m) {
    if (!ours(m->run_id)) return;
    StiffnessDecision d;
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 6; ++i) d.k[a][i] = m->k[a][i];
    d.episode = m->episode;
    d.state_tick = m->state_tick;
    d.utime = m->utime;
    switch (core_.offer_stiffness(d, stream_.has_head() ? &stream_.head() : nullptr)) {
      case StiffnessVerdict::kOutOfRange: {
        ++rejected_stiffness_;
        for (int a = 0; a < 2; ++a)
          if (auto why = stiffness_fault(d.k[a])) {
            health_.warn("STIFFNESS rejected: arm " + std::to_string(a) + " " + *why + " (" + std::to_string(rejected_stiffness_) +
                         " rejected)");
            break;
          }
        return;
      }
      case StiffnessVerdict::kLate: return;  // a late decision for an episode that is over
      case StiffnessVerdict::kNotNewer:
      case StiffnessVerdict::kAhead: ++stale_stiffness_; return;
      case StiffnessVerdict::kApplied: break;
    }
    // The decision's latency on this host's clock: from the state's arrival here to its answer's.
    const StateArrival& a = arrival_[size_t(m->state_tick) % arrival_.size()];
    if (a.episode == m->episode && a.tick == m->state_tick) run_decision_.add(double(monotonic_us() - a.us));
    ++decisions_applied_;
    policy_alive_ = true;
    if (pending_) {
      arm_state_t s = *pending_;
      try_answer(s, pending_key_);
    }
  }

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    last_state_us_ = monotonic_us();
    if (!usable(*s)) {
      // Ours (never latched onto from an unusable message): said, not dropped in silence - in
      // lockstep the sim waits for this state's answer.
      if (s->run_id == 0 || s->run_id != run_.id()) return;
      ++unusable_states_;
      const std::string why = "ARM_STATE for tick " + std::to_string(s->tick) + " unusable: " + unusable_why(*s);
      health_.warn(why);
      if (unusable_states_ <= 10 || unusable_states_ % 1000 == 0)
        std::fprintf(stderr, "controller: %s (%lld so far)\n", why.c_str(), (long long)unusable_states_);
      return;
    }
    if (!ours(s->run_id)) return;
    const StateKey key{s->episode, s->tick, s->utime, state_hash(*s), last_state_us_};
    const StateVerdict v = stream_.classify(key);
    if (stream_.second_publisher() && !second_publisher_reported_) {
      second_publisher_reported_ = true;
      const std::string b = std::string(kSecondPublisher) + ": " + stream_.evidence();
      health_.error(b);
      std::fprintf(stderr, "controller: %s\n", b.c_str());
    }
    if (v == StateVerdict::kRepublished) resend_answer(*s);
    if (v != StateVerdict::kNext) return;  // counted by the stream, reported on HEALTH
    if (s->tick >= 0) arrival_[size_t(s->tick) % arrival_.size()] = {s->episode, s->tick, last_state_us_};
    try_answer(*s, key);
  }

  // Answers s unless it must wait: for its episode's plan, or (--await-stiffness N, lockstep
  // with a policy) at every N-th tick for the STIFFNESS decided from this very state.
  void try_answer(const arm_state_t& s, const StateKey& key) {
    if (core_.drop_plan_older_than(s.episode, s.utime)) {
      ++stale_plans_;
      std::fprintf(stderr, "controller: the plan held for episode %lld was sent before the episode began: a copy, dropped (%lld so far)\n",
                   (long long)s.episode, (long long)stale_plans_);
    }
    const bool need_plan = !core_.ready_for(s.episode);
    const bool need_k = !core_.hold() && opt_.await_stiffness > 0 && policy_alive_ && s.tick % opt_.await_stiffness == 0 &&
                        !core_.has_decision_for(s.episode, s.tick);
    if (need_plan || need_k) {
      if (!pending_ || pending_->episode != s.episode || pending_->tick != s.tick) pending_since_us_ = monotonic_us();
      pending_ = s;  // answered as soon as what it waits for arrives
      pending_key_ = key;
      if (!need_plan && monotonic_us() - pending_since_us_ > kAwaitStiffnessMs * 1000) {
        // The policy is gone or late: go on with the K held, say so (lockstep stays alive).
        ++stiffness_timeouts_;
        policy_alive_ = false;  // no more waiting until a STIFFNESS arrives again
        char b[160];
        std::snprintf(b, sizeof b, "no STIFFNESS for tick %lld within %lld ms: going on with the last K until the policy is back (%lld times)", (long long)s.tick,
                      (long long)kAwaitStiffnessMs, (long long)stiffness_timeouts_);
        health_.error(b);
        std::fprintf(stderr, "controller: %s\n", b);
      } else {
        return;
      }
    }
    pending_.reset();
    stream_.accept(key);
    if (stream_.clock_steps() > clock_steps_reported_) {
      clock_steps_reported_ = stream_.clock_steps();
      char b[200];
      std::snprintf(b, sizeof b, "ARM_STATE: the publisher's clock stepped by %+.1f ms; its stream goes on from tick %lld (%lld steps so far)",
                    1e-3 * double(stream_.last_clock_step_us()), (long long)s.tick, (long long)clock_steps_reported_);
      health_.warn(b);
      std::fprintf(stderr, "controller: %s\n", b);
    }
    answer(s);
  }

  // The state we answered, sent again: a lockstep sim republishes it (every 50 ms) while our
  // answer has not arrived, which happens when the datagram is lost in a full receive buffer
  // under load. The same bytes go out again (the sim's guard takes a copy as the same command);
  // at most every kResendGapUs, so a flood of copies of the state is not amplified.
  void resend_answer(const arm_state_t& s) {
    if (seq_ == 0 || cmd_.episode != s.episode || cmd_.state_tick != s.tick) return;
    const int64_t now = monotonic_us();
    if (now - last_send_us_ < kResendGapUs) return;
    fast_->publish(channel::kTorqueCmd, &cmd_);
    last_send_us_ = now;
    ++resent_;
  }

  void answer(const arm_state_t& s) {
    auto t_in = std::chrono::steady_clock::now();
    ControlOutput out;
    core_.tick(s.episode, view_of(s), {s.sim_time, bool(s.fallback), s.commands_applied, s.commands_rejected}, &out);
    // The law alone, so that the exit line can tell it from the publish (a multicast send is
    // delivered to every subscriber's socket inside the sender's syscall).
    run_law_.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_in).count());
    cmd_.utime = wall_us();
    cmd_.seq = ++seq_;
    cmd_.run_id = run_.id();
    cmd_.episode = s.episode;
    cmd_.state_tick = s.tick;
    for (int i = 0; i < 14; ++i) cmd_.tau[i] = out.tau[i];
    for (int a = 0; a < 2; ++a) {
      cmd_.finger_width[a] = out.finger_width[a];
      cmd_.finger_force[a] = out.finger_force[a];
    }
    fast_->publish(channel::kTorqueCmd, &cmd_);
    last_send_us_ = monotonic_us();
    double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_in).count();
    compute_.add(us);
    run_compute_.add(us);
    if (!core_.hold()) publish_status(s, out, us);
  }

  void publish_status(const arm_state_t& s, const ControlOutput& out, double tick_us) {
    controller_status_t& st = status_;
    const PlanSample& ref = core_.task()->ref();
    const StiffnessPair& k = core_.stiffness();
    st.utime = wall_us();
    st.run_id = run_.id();
    st.tick = seq_;
    st.state_tick = s.tick;
    st.episode = s.episode;
    st.stage = int8_t(ref.stage);
    st.controller = status_code(core_.mode());
    for (int a = 0; a < 2; ++a) {
      ref.ee[a].pose.to7(st.x_ref[a]);
      out.x[a].to7(st.x[a]);
      for (int i = 0; i < 6; ++i) {
        st.ee_error[a][i] = out.ee_error[a][i];
        st.k[a][i] = k[a][i];
      }
      for (int i = 0; i < 36; ++i) st.d[a][i] = out.D[a](i / 6, i % 6);
    }
    ref.object.pose.to7(st.object_ref);
    for (int k = 0; k < 7; ++k) st.object[k] = s.object_pose[k];
    st.object_error = object_error(ref, Eigen::Vector3d(s.object_pose[0], s.object_pose[1], s.object_pose[2]));
    st.qp_status = int8_t(out.qp_status);
    st.qp_iterations = out.qp_iterations;
    st.qp_solve_us = out.qp_solve_us;
    st.tick_us = tick_us;
    write_metrics(core_.task()->metrics(), &st);
    fast_->publish(channel::kControllerStatus, &st);
    if (seq_ % 100 == 0 || st.stage != last_stage_) lcm_.publish(channel::kControllerStatus10Hz, &st);
    last_stage_ = st.stage;
  }

  int64_t clock_steps_reported_ = 0;
  static constexpr int64_t kAwaitStiffnessMs = 2000;
  int64_t pending_since_us_ = 0, stiffness_timeouts_ = 0;
  bool policy_alive_ = true;
  ControllerNodeOptions opt_;
  RunFilter run_;
  lcm::LCM lcm_;
  std::unique_ptr<lcm::LCM> fast_owned_;
  lcm::LCM* fast_ = &lcm_;  // ControllerNodeOptions::fast_url
  Subscriptions subs_;
  HealthReporter health_;
  DualArmModel model_;
  ControllerCore core_;  // the plans, the K in force, the law or the hold
  std::optional<arm_state_t> pending_;
  torque_command_t cmd_{};
  controller_status_t status_{};
  int8_t last_stage_ = -1;
  int64_t rejected_plans_ = 0, stale_plans_ = 0, unusable_states_ = 0;
  StateStream stream_;  // which ARM_STATEs are the next of our stream, which copies or strangers
  StateKey pending_key_;
  bool second_publisher_reported_ = false;
  int64_t reported_dropped_ = 0;
  static constexpr int64_t kResendGapUs = 10000;
  int64_t last_send_us_ = 0, resent_ = 0;  // resend_answer()
  static constexpr const char* kSecondPublisher = "a second ARM_STATE publisher on this run";
  int64_t seq_ = 0, last_state_us_ = 0, rejected_stiffness_ = 0, stale_stiffness_ = 0;
  SampleStats compute_{2000};
  LogHistogram run_compute_, run_law_;  // whole run, reported at exit
  struct StateArrival {
    int64_t episode = -1, tick = -1, us = 0;
  };
  std::array<StateArrival, 512> arrival_{};  // the last states' arrival times, by tick
  LogHistogram run_decision_;               // state to STIFFNESS, whole run, reported at exit
  int64_t decisions_applied_ = 0;
};

}  // namespace

int run_controller_node(const ControllerNodeOptions& options, const std::atomic<bool>& stop) {
  ControllerNode node(options);
  return node.run(stop);
}

std::unique_ptr<LcmNode> make_controller_node(const ControllerNodeOptions& options) { return std::make_unique<ControllerNode>(options); }

}  // namespace davil
