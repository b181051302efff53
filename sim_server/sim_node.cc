#include "sim_server/sim_node.h"

#include <davil/arm_state_t.hpp>
#include <davil/health_t.hpp>
#include <davil/task_request_t.hpp>
#include <davil/torque_command_t.hpp>

#include <poll.h>

#include <cmath>
#include <cstdio>

#include "node/bus.h"
#include "node/health.h"
#include "node/task_confirmation.h"
#include "node/run_id.h"
#include "node/sender_time.h"
#include "node/histogram.h"
#include "node/stats.h"

namespace davil {

namespace {

class SimNode : public LcmNode {
 public:
  SimNode(const SimNodeOptions& o)
      : opt_(o), lcm_(o.lcm_url), sim_(o.scene, o.condition, o.stale_ms), run_(o.run_id ? o.run_id : random_run_id()) {
    require_good(lcm_, o.lcm_url);
    if (!o.fast_url.empty()) {
      fast_owned_ = std::make_unique<lcm::LCM>(o.fast_url);
      require_good(*fast_owned_, o.fast_url);
      fast_ = fast_owned_.get();
    }
    std::fprintf(stderr, "sim_server: run id %s\n", run_id_text(run_.id()).c_str());
    subs_.add(*fast_, channel::kTorqueCmd, this, &SimNode::on_command);
    subs_.add(lcm_, channel::kTaskRequest, this, &SimNode::on_task);
    health_.watch(&subs_);
    state_msg_.num_joints = kDof;
    state_msg_.q.resize(kDof);
    state_msg_.qd.resize(kDof);
    state_msg_.tau.resize(kDof);
  }

  int run(const std::atomic<bool>& stop) override { return opt_.lockstep ? run_lockstep(stop) : run_realtime(stop); }

  void deliver(const std::string& channel, const void* data, int size) override {
    subs_.deliver(channel, data, size);
    drain(lcm_);
    if (fast_ != &lcm_) drain(*fast_);
  }

 private:
  void on_command(const lcm::ReceiveBuffer*, const std::string&, const torque_command_t* m) {
    if (!run_.accept(m->run_id, "sim_server")) return;  // another group's controller, a replayed log
    if (m->episode != episode_) {  // a command answering another episode's state (a replay, a late one)
      ++stale_messages_;
      return;
    }
    TorqueCommand c;
    c.state_tick = m->state_tick;
    c.num_joints = m->num_joints == int(m->tau.size()) ? m->num_joints : -1;
    c.tau = m->tau.data();
    for (int a = 0; a < 2; ++a) {
      c.finger_width[a] = m->finger_width[a];
      c.finger_force[a] = m->finger_force[a];
    }
    Verdict v = sim_.submit(c);
    if (v != Verdict::kAccepted) {
      const int64_t rejected = sim_.guard().rejected();
      if (rejected <= 10 || rejected % 1000 == 0)
        std::fprintf(stderr, "sim_server: rejected command seq %lld for tick %lld: %s (%lld rejected so far)\n",
                     (long long)m->seq, (long long)m->state_tick, to_string(v), (long long)rejected);
      rejected_since_publish_ = true;
      return;
    }
    if (m->state_tick == sim_.state().tick) answered_ = true;
    int64_t& sent = published_us_[m->state_tick & 1023];
    if (!opt_.lockstep && sent > 0) {  // the first answer of a tick (not a copy of it)
      double us = double(monotonic_us() - sent);
      latency_.add(us);
      run_latency_.add(us);
      sent = 0;
    }
  }

  void on_task(const lcm::ReceiveBuffer*, const std::string&, const task_request_t* m) {
    if (!run_.accept(m->run_id, "sim_server")) return;
    // Episodes only advance within a run: a repeated request (resent until answered) or one of an
    // earlier episode (a replay) would reset the arms mid-carry; it is dropped and counted.
    if (has_task_ && m->episode <= episode_) {
      ++stale_messages_;
      return;
    }
    if (!supersedes(m->utime, task_utime_)) {  // a copy of an earlier request with its episode changed
      ++stale_messages_;
      return;
    }
    const int64_t unconfirmed = confirmation_.unconfirmed();
    if (!confirmation_.offer(*m)) {  // one packet could be a corrupted copy: wait for its twin
      if (confirmation_.unconfirmed() > unconfirmed && (confirmation_.unconfirmed() <= 10 || confirmation_.unconfirmed() % 1000 == 0))
        std::fprintf(stderr, "sim_server: a task request found no second copy before another came: dropped (%lld so far; requests are acted on when two copies agree)\n",
                     (long long)confirmation_.unconfirmed());
      return;
    }
    try {
      Eigen::Matrix<double, 7, 1> pose;
      for (int k = 0; k < 7; ++k) pose[k] = m->start_pose[k];
      sim_.start(m->object, m->mass, pose, uint64_t(m->seed));
      episode_ = m->episode;
      task_utime_ = m->utime;
      has_task_ = true;
      health_.ok();
      answered_ = false;
      reset_pending_ = true;
      std::fprintf(stderr, "sim_server: episode %lld: %s at %g kg\n", (long long)episode_, m->object.c_str(), m->mass);
    } catch (const std::exception& e) {
      // Named, not an error of the sim: it goes on serving (status stays healthy).
      const std::string why = std::string("task request rejected: ") + e.what();
      health_.warn(why);
      if (++rejected_tasks_ <= 10 || rejected_tasks_ % 1000 == 0)
        std::fprintf(stderr, "sim_server: %s (%lld so far)\n", why.c_str(), (long long)rejected_tasks_);
    }
  }

  void step() {
    sim_.step();
    answered_ = false;
  }

  void publish_state() {
    const SimState& s = sim_.state();  // as the driver reports it (a republished state is the same)
    arm_state_t& m = state_msg_;
    m.utime = wall_us();
    m.run_id = run_.id();
    m.tick = s.tick;
    m.episode = episode_;
    m.sim_time = s.time;
    for (int i = 0; i < kDof; ++i) {
      m.q[i] = s.q[i];
      m.qd[i] = s.qd[i];
      m.tau[i] = s.tau[i];
    }
    for (int a = 0; a < 2; ++a) {
      m.finger_width[a] = s.finger_width[a];
      for (int k = 0; k < 7; ++k) m.tool_pose[a][k] = s.tool_pose[a][k];
      for (int k = 0; k < 6; ++k) m.wrench[a][k] = s.wrench[a][k];
    }
    m.object_valid = true;
    for (int k = 0; k < 7; ++k) m.object_pose[k] = s.object_pose[k];
    for (int k = 0; k < 6; ++k) m.object_twist[k] = s.object_twist[k];
    m.contact_count = s.contacts;
    const CommandGuard& g = sim_.guard();
    m.fallback = g.fallback();
    m.commands_applied = g.applied();
    m.commands_rejected = g.rejected();
    m.commands_clamped = g.clamped();
    published_us_[s.tick & 1023] = monotonic_us();
    fast_->publish(channel::kArmState, &m);
    // With a fast bus, the main bus (policy, trajectory, tools) gets every 10th state: enough
    // for the policy's decision ticks (multiples of 10) and each episode's first state.
    if (fast_ != &lcm_ && m.tick % kMainStateEvery == 0) lcm_.publish(channel::kArmState, &m);
    rejected_since_publish_ = false;
  }

  void maybe_health(int64_t) {
    if (!health_.due()) return;
    health_t& h = health_.msg();
    h.run_id = run_.id();
    h.foreign_messages = run_.rejected();
    h.replayed_messages = stale_messages_;
    h.late_ticks = late_ticks_;
    h.period_p50_us = period_.percentile(0.5);
    h.period_p99_us = period_.percentile(0.99);
    h.period_max_us = period_.max();
    h.latency_p50_us = latency_.percentile(0.5);
    h.latency_p99_us = latency_.percentile(0.99);
    h.latency_max_us = latency_.max();
    health_.tick(sim_.state().tick);  // stamps, adds the subscriptions' counts, publishes
    period_.clear();
    latency_.clear();
  }

  bool done() const { return opt_.duration_s > 0 && sim_.scene().data()->time >= opt_.duration_s - 1e-9; }

  int run_lockstep(const std::atomic<bool>& stop) {
    publish_state();
    int64_t waiting_since = monotonic_us(), last_pub = waiting_since;
    while (!stop && !done()) {
      handle_either(lcm_, *fast_, 5000);
      int64_t now = monotonic_us();
      maybe_health(now);
      if (reset_pending_) {
        reset_pending_ = false;
        publish_state();
        waiting_since = last_pub = now;
        continue;
      }
      if (answered_) {
        step();
        publish_state();
        waiting_since = last_pub = now;
        continue;
      }
      if (rejected_since_publish_ || now - last_pub > 50000) {
        publish_state();
        last_pub = now;
      }
      if (now - waiting_since > opt_.timeout_ms * 1000) {
        std::fprintf(stderr, "sim_server: lockstep timeout: no valid command for tick %lld within %lld ms\n",
                     (long long)sim_.state().tick, (long long)opt_.timeout_ms);
        return 3;
      }
    }
    return 0;
  }

  int run_realtime(const std::atomic<bool>& stop) {
    RtClock clock(int64_t(sim_.timestep() * 1e9));
    int64_t prev = monotonic_us();
    while (!stop && !done()) {
      drain(lcm_);
      drain(*fast_);
      const int64_t woke = monotonic_us();
      if (reset_pending_) {
        reset_pending_ = false;  // this tick publishes the reset state (tick 0) instead of stepping
      } else {
        step();
      }
      publish_state();
      int64_t now = monotonic_us();
      run_work_.add(double(now - woke));
      maybe_health(now);
      // Handle commands as they arrive until the next deadline (they are applied at the next
      // tick either way; this only makes the latency measurement and staleness exact).
      clock.wait_next([&](int64_t timeout_us) { handle_either(lcm_, *fast_, timeout_us); });
      late_ticks_ = clock.late_ticks();
      run_wake_.add(double(clock.last_wake_delay_ns()) * 1e-3);
      int64_t t = monotonic_us();
      period_.add(double(t - prev));
      prev = t;
    }
    std::fprintf(stderr,
                 "sim_server: %lld ticks, %lld late, %lld commands rejected; state->command latency over %llu commands: "
                 "p50 %.0f us, p99 %.0f us, p99.9 %.0f us, max %.0f us\n",
                 (long long)sim_.state().tick, (long long)late_ticks_, (long long)sim_.guard().rejected(), (unsigned long long)run_latency_.count(),
                 run_latency_.percentile(0.5), run_latency_.percentile(0.99), run_latency_.percentile(0.999),
                 run_latency_.max());
    // What late ticks are made of: the scheduler waking us late (cyclictest's measure) or the
    // tick's own work (drain, physics step, publish) running long.
    std::fprintf(stderr,
                 "sim_server: wake-up delay p50 %.0f us, p99.9 %.0f us, max %.0f us; work per tick p50 %.0f us, "
                 "p99 %.0f us, p99.9 %.0f us, max %.0f us\n",
                 run_wake_.percentile(0.5), run_wake_.percentile(0.999), run_wake_.max(), run_work_.percentile(0.5),
                 run_work_.percentile(0.99), run_work_.percentile(0.999), run_work_.max());
    return 0;
  }

  SimNodeOptions opt_;
  lcm::LCM lcm_;
  std::unique_ptr<lcm::LCM> fast_owned_;
  lcm::LCM* fast_ = &lcm_;  // ARM_STATE and TORQUE_CMD (SimNodeOptions::fast_url)
  static constexpr int64_t kMainStateEvery = 10;
  Subscriptions subs_;
  SimCore sim_;     // the scene behind its guard, with the condition
  RunFilter run_;  // our run: commands and task requests of any other are rejected and counted
  arm_state_t state_msg_{};
  int64_t episode_ = 0, rejected_tasks_ = 0, stale_messages_ = 0, task_utime_ = 0;
  TaskConfirmation confirmation_;
  bool has_task_ = false;
  bool answered_ = false, reset_pending_ = false, rejected_since_publish_ = false;
  int64_t published_us_[1024]{};
  int64_t late_ticks_ = 0;
  SampleStats period_{2000}, latency_{2000};
  LogHistogram run_latency_, run_wake_, run_work_;  // whole run (real-time mode), reported at exit
  HealthReporter health_{lcm_, "sim_server"};
};

}  // namespace

int run_sim_node(const SimNodeOptions& options, const std::atomic<bool>& stop) {
  SimNode node(options);
  return node.run(stop);
}

std::unique_ptr<LcmNode> make_sim_node(const SimNodeOptions& options) { return std::make_unique<SimNode>(options); }

}  // namespace davil
