#include "controller/controller_node.h"

#include "controller/arm_state_msg.h"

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

#include "controller/state_stream.h"
#include "controller/task_controller.h"
#include "node/bus.h"
#include "node/run_id.h"
#include "node/sender_time.h"
#include "node/health.h"
#include "node/histogram.h"
#include "node/stats.h"
#include "trajectory/plan_msg.h"

namespace davil {

namespace {

// controller_status_t.controller: 0 QP variable impedance, 1 conventional IC, 2 gravity hold, 3 ic-osc.
int8_t controller_code(const std::string& mode) {
  if (mode == "qp") return 0;
  if (mode == "ic") return 1;
  if (mode == "hold") return 2;
  return 3;  // ic-osc (the constructor refuses any other mode)
}

class ControllerNode : public LcmNode {
 public:
  explicit ControllerNode(const ControllerNodeOptions& o)
      : opt_(o), run_(o.run_id), lcm_(o.lcm_url), health_(lcm_, "controller") {
    require_good(lcm_, o.lcm_url);
    if (!o.fast_url.empty()) {
      fast_owned_ = std::make_unique<lcm::LCM>(o.fast_url);
      require_good(*fast_owned_, o.fast_url);
      fast_ = fast_owned_.get();
    }
    if (o.mode != "hold" && o.mode != "qp" && o.mode != "ic" && o.mode != "ic-osc")
      throw std::invalid_argument("unknown controller mode '" + o.mode + "': valid modes are qp, ic, ic-osc, hold");
    if (o.mode != "hold") {
      TaskControllerConfig c;
      c.law = o.mode;
      c.solver = o.solver;
      ctl_.emplace(model_, c);
    }
    k_ = {o.default_k, o.default_k};
    subs_.add(*fast_, channel::kArmState, this, &ControllerNode::on_state);
    subs_.add(lcm_, channel::kPlan, this, &ControllerNode::on_plan);
    subs_.add(lcm_, channel::kStiffness, this, &ControllerNode::on_stiffness);
    health_.watch(&subs_);
    cmd_.num_joints = 14;
    cmd_.tau.resize(14);
  }

  int run(const std::atomic<bool>& stop) override {
    int64_t last_state = monotonic_us();
    while (!stop && !finished_) {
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
      health_.tick(answered_tick_);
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
    // A decision handled before its own state (both buses ready at once) has no arrival to
    // measure from, so the latency covers the decisions that came after their state.
    if (run_decision_.count() > 0)
      std::fprintf(stderr,
                   "controller: policy decisions: %lld applied; state to its STIFFNESS over %llu of them: p50 %.0f us, p99 %.0f us, "
                   "max %.0f us\n",
                   (long long)decisions_applied_, (unsigned long long)run_decision_.count(), run_decision_.percentile(0.5),
                   run_decision_.percentile(0.99), run_decision_.max());
    if (opt_.mode == "hold" && have_first_) {
      double drift = (last_q_ - q0_).cwiseAbs().maxCoeff();
      std::printf("joint drift: %.3e rad (max over 14 joints after %.3f s)\n", drift, last_time_ - t0_);
      std::printf("driver: %lld of %lld ticks applied our command, %lld rejected, %lld in fallback\n",
                  (long long)hold_applied_, (long long)hold_ticks_, (long long)hold_rejected_,
                  (long long)hold_fallback_ticks_);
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
    if (plans_.count(m->episode) || (started_ && m->episode < answered_episode_)) return;
    try {
      plans_.emplace(m->episode, from_msg(*m));
      health_.ok();
    } catch (const std::exception& e) {
      health_.warn(std::string("plan rejected: ") + e.what());
      if (++rejected_plans_ <= 10 || rejected_plans_ % 1000 == 0)
        std::fprintf(stderr, "controller: plan for episode %lld rejected: %s (%lld so far)\n", (long long)m->episode, e.what(),
                     (long long)rejected_plans_);
      return;
    }
    while (plans_.size() > 4) {  // keep the running episode's and the nearest ones after it
      auto last = std::prev(plans_.end());
      plans_.erase(last->first == answered_episode_ ? plans_.begin() : last);
    }
    if (pending_ && pending_->episode == m->episode) {
      arm_state_t s = *pending_;
      try_answer(s, pending_key_);
    }
  }

  const Plan* plan_for(int64_t episode) const {
    auto it = plans_.find(episode);
    return it == plans_.end() ? nullptr : &it->second;
  }

  void on_stiffness(const lcm::ReceiveBuffer*, const std::string&, const stiffness_t* m) {
    if (!ours(m->run_id)) return;
    StiffnessPair k;
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 6; ++i) {
        if (!std::isfinite(m->k[a][i]) || m->k[a][i] < 0 || m->k[a][i] > kMaxStiffness) {
          ++rejected_stiffness_;
          char b[200];
          std::snprintf(b, sizeof b, "STIFFNESS rejected: arm %d axis %d is %g, outside [0, %g] (%lld rejected)", a, i, m->k[a][i],
                        kMaxStiffness, (long long)rejected_stiffness_);
          health_.warn(b);
          return;
        }
        k[a][i] = m->k[a][i];
      }
    if (m->episode < answered_episode_) return;  // a late decision for an episode that is over
    // Decisions only advance: an older or repeated one (a replay, a copy) is dropped, and so is
    // one from a state far ahead of any published (a corrupted copy would hold off the real ones).
    if (m->episode < k_episode_ || (m->episode == k_episode_ && m->state_tick <= k_tick_) || !supersedes(m->utime, k_utime_)) {
      ++stale_stiffness_;
      return;
    }
    if (stream_.has_head() && (m->episode > stream_.head().episode + 1 ||
                               (m->episode == stream_.head().episode && m->state_tick > stream_.head().tick + kAheadTicks) ||
                               (m->episode > stream_.head().episode && m->state_tick > kAheadTicks))) {
      ++stale_stiffness_;
      return;
    }
    // The decision's latency on this host's clock: from the state's arrival here to its answer's.
    const StateArrival& a = arrival_[size_t(m->state_tick) % arrival_.size()];
    if (a.episode == m->episode && a.tick == m->state_tick) run_decision_.add(double(monotonic_us() - a.us));
    ++decisions_applied_;
    k_ = k;
    k_episode_ = m->episode;
    k_tick_ = m->state_tick;
    k_utime_ = m->utime;
    policy_alive_ = true;
    if (pending_) {
      arm_state_t s = *pending_;
      try_answer(s, pending_key_);
    }
  }

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    last_state_us_ = monotonic_us();
    if (!usable(*s) || !ours(s->run_id)) return;
    const StateKey key{s->episode, s->tick, s->utime, state_hash(*s), last_state_us_};
    const StateVerdict v = stream_.classify(key);
    if (stream_.second_publisher() && !second_publisher_reported_) {
      second_publisher_reported_ = true;
      const std::string b = std::string(kSecondPublisher) + ": " + stream_.evidence();
      health_.error(b);
      std::fprintf(stderr, "controller: %s\n", b.c_str());
    }
    if (v != StateVerdict::kNext) return;  // counted by the stream, reported on HEALTH
    if (s->tick >= 0) arrival_[size_t(s->tick) % arrival_.size()] = {s->episode, s->tick, last_state_us_};
    try_answer(*s, key);
  }

  // Answers s unless it must wait: for its episode's plan, or (--await-stiffness N, lockstep
  // with a policy) at every N-th tick for the STIFFNESS decided from this very state.
  void try_answer(const arm_state_t& s, const StateKey& key) {
    const bool need_plan = opt_.mode != "hold" && plan_for(s.episode) == nullptr;
    const bool need_k = opt_.mode != "hold" && opt_.await_stiffness > 0 && policy_alive_ && s.tick % opt_.await_stiffness == 0 &&
                        !(k_episode_ == s.episode && k_tick_ >= s.tick);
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
    answer(s);
  }

  void answer(const arm_state_t& s) {
    auto t_in = std::chrono::steady_clock::now();
    ArmStateView v = view_of(s);
    bool new_episode = s.episode != answered_episode_ || !started_;
    // States missed for longer than the driver's staleness limit: the driver held the arms
    // (its fallback), so the plan waits for them (TaskController::resume_after_outage).
    const int64_t missed = new_episode ? 0 : s.tick - answered_tick_ - 1;
    answered_episode_ = s.episode;
    answered_tick_ = s.tick;
    answered_us_ = monotonic_us();
    ControlOutput out;
    if (opt_.mode == "hold") {
      out.tau = model_.bias(v.q, v.qd, v.finger_width);
      out.finger_width = v.finger_width;
      out.finger_force = {kMaxGrip, kMaxGrip};
      if (!have_first_) {
        q0_ = v.q;
        t0_ = s.sim_time;
        have_first_ = true;
      }
      last_q_ = v.q;
      last_time_ = s.sim_time;
      // What the driver did with our commands: a hold that the sim's own fallback did for us
      // (every command rejected or stale) would drift just as little, so it is reported too.
      if (s.tick > 2 && s.fallback) ++hold_fallback_ticks_;
      hold_applied_ = s.commands_applied;
      hold_rejected_ = s.commands_rejected;
      hold_ticks_ = s.tick;
      if (opt_.duration_s > 0 && s.sim_time - t0_ >= opt_.duration_s - 1e-9) finished_ = true;
    } else {
      if (new_episode) ctl_->start(*plan_for(s.episode), v);
      if (missed > kHeldTicks) ctl_->resume_after_outage(s.tick);
      ctl_->step(v, k_, &out);
    }
    // The law alone, so that the exit line can tell it from the publish (a multicast send is
    // delivered to every subscriber's socket inside the sender's syscall).
    run_law_.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_in).count());
    started_ = true;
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
    double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_in).count();
    compute_.add(us);
    run_compute_.add(us);
    if (opt_.mode != "hold") publish_status(s, out, us);
  }

  void publish_status(const arm_state_t& s, const ControlOutput& out, double tick_us) {
    controller_status_t& st = status_;
    const PlanSample& ref = ctl_->ref();
    const EpisodeMetrics& m = ctl_->metrics();
    st.utime = wall_us();
    st.run_id = run_.id();
    st.tick = seq_;
    st.state_tick = s.tick;
    st.episode = s.episode;
    st.stage = int8_t(ref.stage);
    st.controller = controller_code(opt_.mode);
    for (int a = 0; a < 2; ++a) {
      ref.ee[a].pose.to7(st.x_ref[a]);
      out.x[a].to7(st.x[a]);
      for (int i = 0; i < 6; ++i) {
        st.ee_error[a][i] = out.ee_error[a][i];
        st.k[a][i] = k_[a][i];
      }
      for (int i = 0; i < 36; ++i) st.d[a][i] = out.D[a](i / 6, i % 6);
      st.ee_tracking_error[a] = m.ee_error(a);
    }
    ref.object.pose.to7(st.object_ref);
    for (int k = 0; k < 7; ++k) st.object[k] = s.object_pose[k];
    st.object_error = (ref.object.pose.p - Eigen::Vector3d(s.object_pose[0], s.object_pose[1], s.object_pose[2])).norm();
    st.qp_status = int8_t(out.qp_status);
    st.qp_iterations = out.qp_iterations;
    st.qp_solve_us = out.qp_solve_us;
    st.tick_us = tick_us;
    st.tracking_error = m.tracking_error();
    st.carry_error = m.carry_error();
    st.max_abs_torque = m.max_abs_torque();
    st.max_internal_force = m.max_internal_force();
    st.max_object_error = m.max_object_error();
    st.infeasible_ticks = m.infeasible_ticks();
    st.dropped = m.dropped();
    st.success = m.success();
    st.torque_digest = int64_t(m.torque_digest());
    fast_->publish(channel::kControllerStatus, &st);
    if (seq_ % 100 == 0 || st.stage != last_stage_) lcm_.publish(channel::kControllerStatus10Hz, &st);
    last_stage_ = st.stage;
  }

  static constexpr double kMaxGrip = 70.0;
  static constexpr int64_t kAwaitStiffnessMs = 2000;
  static constexpr int64_t kAheadTicks = 100;  // a decision may come from a state we have not answered yet
  static constexpr int64_t kHeldTicks = 20;  // sim_server --stale-ms default: beyond it the driver holds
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
  std::optional<TaskController> ctl_;
  std::map<int64_t, Plan> plans_;  // by episode
  std::optional<arm_state_t> pending_;
  StiffnessPair k_;
  torque_command_t cmd_{};
  controller_status_t status_{};
  int64_t k_episode_ = -1, k_tick_ = -1, k_utime_ = 0;
  int8_t last_stage_ = -1;
  int64_t answered_us_ = 0, rejected_plans_ = 0;
  StateStream stream_;  // which ARM_STATEs are the next of our stream, which copies or strangers
  StateKey pending_key_;
  bool second_publisher_reported_ = false;
  int64_t reported_dropped_ = 0;
  static constexpr const char* kSecondPublisher = "a second ARM_STATE publisher on this run";
  int64_t seq_ = 0, answered_tick_ = -1, answered_episode_ = -1, last_state_us_ = 0, rejected_stiffness_ = 0, stale_stiffness_ = 0;
  bool started_ = false, have_first_ = false, finished_ = false;
  int64_t hold_applied_ = 0, hold_rejected_ = 0, hold_ticks_ = 0, hold_fallback_ticks_ = 0;
  Vector14d q0_ = Vector14d::Zero(), last_q_ = Vector14d::Zero();
  double t0_ = 0, last_time_ = 0;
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
