#include "policy_server/policy_node.h"

#include <davil/arm_state_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/task_request_t.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include "node/bus.h"
#include "node/health.h"

namespace davil {

namespace {

class PolicyNode {
 public:
  explicit PolicyNode(const PolicyNodeOptions& o) : lcm_(o.lcm_url), health_(lcm_, "policy_server") {
    require_good(lcm_, o.lcm_url);
    if (o.source == "fixed") source_ = std::make_unique<FixedStiffness>(o.fixed_k);
    else if (o.source == "uniform") source_ = std::make_unique<UniformStiffness>(oic_stiffness());
    else throw std::invalid_argument("unknown stiffness source '" + o.source + "': valid sources are fixed, uniform");
    if (!(o.rate_hz > 0 && o.rate_hz <= 1000)) throw std::invalid_argument("rate must be in (0, 1000] Hz");
    period_ = std::max<int64_t>(1, std::llround(1000.0 / o.rate_hz));
    lcm_.subscribe(channel::kTaskRequest, &PolicyNode::on_task, this);
    lcm_.subscribe(channel::kArmState, &PolicyNode::on_state, this);
  }

  int run(const std::atomic<bool>& stop) {
    while (!stop) {
      lcm_.handleTimeout(20);
      health_.tick(seq_);
    }
    return 0;
  }

 private:
  void on_task(const lcm::ReceiveBuffer*, const std::string&, const task_request_t* m) { seeds_[m->episode] = m->seed; }

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    if (s->episode != episode_) {
      episode_ = s->episode;
      auto it = seeds_.find(s->episode);
      source_->reset(uint64_t(it != seeds_.end() ? it->second : s->episode));
      last_tick_ = -1;
    }
    // One K per period of simulated time; a republished state (lockstep) is not a new tick.
    if (s->tick <= last_tick_ || s->tick % period_ != 0) return;
    last_tick_ = s->tick;
    StiffnessPair k = source_->at(s->tick);
    msg_.utime = wall_us();
    msg_.seq = ++seq_;
    msg_.state_tick = s->tick;
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 6; ++i) msg_.k[a][i] = k[a][i];
    lcm_.publish(channel::kStiffness, &msg_);
  }

  lcm::LCM lcm_;
  HealthReporter health_;
  std::unique_ptr<StiffnessSource> source_;
  std::map<int64_t, int64_t> seeds_;
  int64_t period_ = 20, episode_ = -1, last_tick_ = -1, seq_ = 0;
  stiffness_t msg_{};
};

}  // namespace

int run_policy_node(const PolicyNodeOptions& options, const std::atomic<bool>& stop) {
  PolicyNode node(options);
  return node.run(stop);
}

}  // namespace davil
