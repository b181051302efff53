#include "policy_server/policy_node.h"

#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/task_request_t.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "node/arm_state_msg.h"
#include "trajectory/plan_book.h"
#include "node/state_stream.h"
#include "policy/decision_clock.h"
#include "policy/policy_core.h"
#include "node/bus.h"
#include "node/health.h"
#include "node/run_id.h"
#include "node/sender_time.h"
#include "node/task_confirmation.h"
#include "node/stats.h"
#include "policy_server/state_spacing.h"
#include "trajectory/plan_msg.h"

namespace davil {

namespace {

class PolicyNode : public LcmNode {
 public:
  explicit PolicyNode(const PolicyNodeOptions& o) : run_(o.run_id), lcm_(o.lcm_url), health_(lcm_, "policy_server") {
    require_good(lcm_, o.lcm_url);
    if (o.source == StiffnessSourceKind::kPolicy) {
      if (o.policy_file.empty()) throw std::invalid_argument("--source policy needs --policy FILE");
      // A missing or foreign file is an error at start. Greedy: each axis' most likely bin.
      policy_.emplace(Policy::load(o.policy_file), true);
      clock_ = policy_->policy().clock();
    } else {
      if (o.source == StiffnessSourceKind::kFixed) source_ = std::make_unique<FixedStiffness>(o.fixed_k);
      else source_ = std::make_unique<UniformStiffness>(oic_stiffness());
      clock_ = DecisionClock::at_rate(o.rate_hz);
    }
    subs_.add(lcm_, channel::kTaskRequest, this, &PolicyNode::on_task);
    subs_.add(lcm_, channel::kArmState, this, &PolicyNode::on_state);
    subs_.add(lcm_, channel::kPlan, this, &PolicyNode::on_plan);
    subs_.add(lcm_, channel::kControllerStatus10Hz, this, &PolicyNode::on_status);
    health_.watch(&subs_);
  }

  int run(const std::atomic<bool>& stop) override {
    while (!stop) {
      lcm_.handleTimeout(20);
      if (!fatal_.empty()) throw std::runtime_error(fatal_);
      if (health_.due()) {  // inference time over the last (up to) 2000 decisions
        health_.msg().latency_p50_us = infer_.percentile(0.5);
        health_.msg().latency_p99_us = infer_.percentile(0.99);
        health_.msg().latency_max_us = infer_.max();
        if (infer_.count() >= 2000) infer_.clear();  // a full buffer takes no more samples
      }
      health_.msg().run_id = run_.id();
      health_.msg().foreign_messages = run_.rejected();
      health_.msg().replayed_messages = stale_ + stream_.replayed() + stream_.stale() + stream_.implausible();
      health_.tick(seq_);
    }
    if (resent_ > 0)
      std::fprintf(stderr, "policy_server: %lld STIFFNESS sent again for a state sent again (a lockstep republish after a lost decision, or a copy)\n",
                   (long long)resent_);
    return 0;
  }

  void deliver(const std::string& channel, const void* data, int size) override {
    subs_.deliver(channel, data, size);
    drain(lcm_);
  }

 private:
  void on_task(const lcm::ReceiveBuffer*, const std::string&, const task_request_t* m) {
    // The first confirmed request of an episode gives its seed (node/task_confirmation.h: a
    // corrupted copy, naming a later episode with another seed, has no twin); a few kept.
    if (!run_.accept(m->run_id, "policy_server") || seeds_.count(m->episode)) return;
    if (!confirmation_.offer(*m)) return;
    seeds_[m->episode] = m->seed;
    while (seeds_.size() > 8) seeds_.erase(seeds_.begin());
  }

  void on_plan(const lcm::ReceiveBuffer*, const std::string&, const plan_t* m) {
    // The controller's rules (trajectory/plan_book.h): never one of an earlier episode (a
    // replay), a later-sent one until its episode's first decision, then fixed.
    if (!run_.accept(m->run_id, "policy_server") || !policy_) return;
    if (decided_episode_ >= 0 && m->episode <= decided_episode_) {
      if (m->episode < decided_episode_) ++stale_;
      return;
    }
    try {
      if (!plans_.add(m->episode, from_msg(*m), m->utime, decided_episode_)) return;
    } catch (const std::exception& e) {
      health_.warn(std::string("plan rejected: ") + e.what());
      return;
    }
    if (pending_ && pending_->episode == m->episode) {
      arm_state_t s = *pending_;
      pending_.reset();
      decide(s);
    }
  }

  // The controller's K in force, kept for joining an episode part way (rejoin below).
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const controller_status_t* m) {
    if (!run_.accept(m->run_id, "policy_server") || !supersedes(m->utime, status_utime_)) return;
    Vector6d k;
    for (int i = 0; i < 6; ++i) k[i] = m->k[0][i];
    if (stiffness_fault(k) || k.minCoeff() <= 0) return;  // never a K no source could ask for
    status_utime_ = m->utime;
    status_episode_ = m->episode;
    status_k_ = k;
  }

  // The first state of an episode at a tick past 0: this server (re)started part way. Its
  // decisions go on as the in-process run's would: counted from the episode's start, from the K
  // the controller holds (the last one decided, by the server that died) when its status says it.
  void rejoin(const arm_state_t& s) {
    char b[200];
    if (status_episode_ == s.episode) {
      policy_->rejoin(s.tick, status_k_);
      std::snprintf(b, sizeof b, "joined episode %lld at tick %lld: %lld decisions before, the controller's K (%g %g %g / %g %g %g N/m, Nm/rad) as the previous K",
                    (long long)s.episode, (long long)s.tick, (long long)policy_->decisions(), status_k_[0], status_k_[1], status_k_[2],
                    status_k_[3], status_k_[4], status_k_[5]);
    } else {
      policy_->rejoin(s.tick, policy_->k_prev());
      std::snprintf(b, sizeof b, "joined episode %lld at tick %lld without a controller status of it: the policy's initial K as the previous K",
                    (long long)s.episode, (long long)s.tick);
    }
    health_.warn(b);
    std::fprintf(stderr, "policy_server: %s\n", b);
  }

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    if (!usable(*s) || !run_.accept(s->run_id, "policy_server")) return;
    // The same judgement of the stream as the controller's (StateStream): replays, copies and
    // corrupted states are dropped, so they cannot restart the episode's decisions.
    const StateKey key{s->episode, s->tick, s->utime, state_hash(*s), monotonic_us()};
    const StateVerdict v = stream_.classify(key);
    if (v == StateVerdict::kRepublished) resend_decision(*s);
    if (v != StateVerdict::kNext) return;
    stream_.accept(key);
    if (stream_.clock_steps() > clock_steps_reported_) {
      clock_steps_reported_ = stream_.clock_steps();
      std::fprintf(stderr, "policy_server: ARM_STATE: the publisher's clock stepped by %+.1f ms; its stream goes on from tick %lld\n",
                   1e-3 * double(stream_.last_clock_step_us()), (long long)s->tick);
    }
    if (s->episode != episode_) {
      episode_ = s->episode;
      plans_.drop_older_than(s->episode, s->utime, decided_episode_);  // a copy of an older plan
      auto it = seeds_.find(s->episode);
      uint64_t seed = uint64_t(it != seeds_.end() ? it->second : s->episode);
      if (source_) source_->reset(seed);
      if (policy_) policy_->reset(seed);  // the in-process runner's rule (PolicyCore)
      if (policy_ && s->tick > 0 && s->episode > 0) rejoin(*s);  // episode 0: start-up, no plan, no decisions
      last_tick_ = -1;
      pending_.reset();
    }
    spacing_.observe(s->episode, s->tick);
    if (spacing_.misses(clock_.period_ticks)) {
      fatal_ = "this bus carries every " + std::to_string(spacing_.step()) + "th state (sim_server --fast-url), and a decision every " +
               std::to_string(clock_.period_ticks) + " ticks cannot land on them (the in-process run decides at other ticks): use a policy rate " +
               "whose period is a multiple of " + std::to_string(spacing_.step()) + " ticks (20 or 50 Hz) or run without a fast bus";
      return;
    }
    // One K per period of simulated time; a republished state (lockstep) is not a new tick.
    if (s->tick <= last_tick_ || !clock_.due(s->tick)) return;
    if (policy_ && !plans_.find(s->episode)) {
      pending_ = *s;  // decided as soon as the episode's plan arrives
      return;
    }
    decide(*s);
  }

  // The state we decided from, sent again: a lockstep sim republishes it while the controller,
  // waiting for our STIFFNESS (--await-stiffness), has not answered it, which happens when our
  // datagram is lost in a full receive buffer under load. The same bytes go out again (a copy is
  // not newer to the controller); at most every kResendGapUs, so a flood of copies is not amplified.
  void resend_decision(const arm_state_t& s) {
    if (seq_ == 0 || msg_.episode != s.episode || msg_.state_tick != s.tick) return;
    const int64_t now = monotonic_us();
    if (now - last_send_us_ < kResendGapUs) return;
    lcm_.publish(channel::kStiffness, &msg_);
    last_send_us_ = now;
    ++resent_;
  }

  void decide(const arm_state_t& s) {
    last_tick_ = s.tick;
    StiffnessPair k;
    if (policy_) {
      auto t0 = std::chrono::steady_clock::now();
      PolicyDecision d = policy_->decide(view_of(s), *plans_.find(s.episode), &obs_);
      decided_episode_ = s.episode;
      infer_.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      k = {d.k, d.k};
    } else {
      k = source_->at(s.tick);
    }
    msg_.utime = wall_us();
    msg_.seq = ++seq_;
    msg_.run_id = run_.id();
    msg_.episode = s.episode;
    msg_.state_tick = s.tick;
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 6; ++i) msg_.k[a][i] = k[a][i];
    lcm_.publish(channel::kStiffness, &msg_);
    last_send_us_ = monotonic_us();
  }

  RunFilter run_;  // our group: messages of any other run are ignored
  lcm::LCM lcm_;
  Subscriptions subs_;
  HealthReporter health_;
  std::unique_ptr<StiffnessSource> source_;
  std::optional<PolicyCore> policy_;  // the same decision path as the in-process PolicyStiffness
  PlanBook plans_;
  int64_t decided_episode_ = -1;  // its plan is fixed
  TaskConfirmation confirmation_;
  std::optional<arm_state_t> pending_;
  std::map<int64_t, int64_t> seeds_;
  Eigen::VectorXd obs_;
  SampleStats infer_{2000};
  DecisionClock clock_;
  int64_t episode_ = -1, last_tick_ = -1, seq_ = 0;
  StateSpacing spacing_;
  std::string fatal_;  // a reason to stop, set in a handler (which must not throw into LCM)
  int64_t stale_ = 0, clock_steps_reported_ = 0;
  StateStream stream_;
  stiffness_t msg_{};
  int64_t status_utime_ = 0, status_episode_ = -1;
  Vector6d status_k_ = Vector6d::Zero();
  static constexpr int64_t kResendGapUs = 10000;
  int64_t last_send_us_ = 0, resent_ = 0;  // resend_decision()
};

}  // namespace

int run_policy_node(const PolicyNodeOptions& options, const std::atomic<bool>& stop) {
  PolicyNode node(options);
  return node.run(stop);
}

std::unique_ptr<LcmNode> make_policy_node(const PolicyNodeOptions& options) { return std::make_unique<PolicyNode>(options); }

}  // namespace davil
