#include "controller/controller_node.h"

#include <davil/arm_state_t.hpp>
#include <davil/health_t.hpp>
#include <davil/torque_command_t.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "controller/dual_arm_model.h"
#include "node/bus.h"
#include "node/stats.h"

namespace davil {

namespace {

class ControllerNode {
 public:
  explicit ControllerNode(const ControllerNodeOptions& o) : opt_(o), lcm_(o.lcm_url) {
    require_good(lcm_, o.lcm_url);
    if (o.mode != "hold") throw std::invalid_argument("unknown controller mode '" + o.mode + "': valid modes are hold");
    lcm_.subscribe(channel::kArmState, &ControllerNode::on_state, this);
    cmd_.num_joints = 14;
    cmd_.tau.resize(14);
  }

  int run(const std::atomic<bool>& stop) {
    int64_t last_state = monotonic_us();
    while (!stop && !finished_) {
      if (lcm_.handleTimeout(10) > 0) last_state = monotonic_us();
      int64_t now = monotonic_us();
      publish_health(now);
      if (opt_.state_timeout_ms > 0 && now - last_state > opt_.state_timeout_ms * 1000) {
        std::fprintf(stderr, "controller: no ARM_STATE for %lld ms\n", (long long)opt_.state_timeout_ms);
        return 3;
      }
    }
    if (have_first_) {
      double drift = (last_q_ - q0_).cwiseAbs().maxCoeff();
      std::printf("joint drift: %.3e rad (max over 14 joints after %.3f s)\n", drift, last_time_ - t0_);
    }
    return 0;
  }

 private:
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    if (s->num_joints != 14 || int(s->q.size()) != 14) return;
    if (s->tick <= last_tick_ && s->episode == episode_) return;  // a republished state already answered
    Vector14d q, qd;
    for (int i = 0; i < 14; ++i) {
      q[i] = s->q[i];
      qd[i] = s->qd[i];
    }
    if (!q.allFinite() || !qd.allFinite()) return;
    episode_ = s->episode;
    last_tick_ = s->tick;
    if (!have_first_) {
      q0_ = q;
      t0_ = s->sim_time;
      have_first_ = true;
    }
    last_q_ = q;
    last_time_ = s->sim_time;
    int64_t t_in = monotonic_us();
    Vector14d tau = model_.bias(q, qd, {s->finger_width[0], s->finger_width[1]});
    cmd_.utime = wall_us();
    cmd_.seq = ++seq_;
    cmd_.state_tick = s->tick;
    for (int i = 0; i < 14; ++i) cmd_.tau[i] = tau[i];
    for (int a = 0; a < 2; ++a) {
      cmd_.finger_width[a] = s->finger_width[a];
      cmd_.finger_force[a] = 70.0;
    }
    lcm_.publish(channel::kTorqueCmd, &cmd_);
    compute_.add(double(monotonic_us() - t_in));
    if (opt_.duration_s > 0 && s->sim_time - t0_ >= opt_.duration_s - 1e-9) finished_ = true;
  }

  void publish_health(int64_t now) {
    if (now - last_health_ < 100000) return;
    health_t h{};
    h.utime = wall_us();
    h.process = "controller";
    h.status = 1;
    h.tick = last_tick_;
    h.latency_p50_us = compute_.percentile(0.5);
    h.latency_p99_us = compute_.percentile(0.99);
    h.latency_max_us = compute_.max();
    lcm_.publish(channel::kHealth, &h);
    compute_.clear();
    last_health_ = now;
  }

  ControllerNodeOptions opt_;
  lcm::LCM lcm_;
  DualArmModel model_;
  torque_command_t cmd_{};
  int64_t seq_ = 0, last_tick_ = -1, episode_ = 0, last_health_ = 0;
  bool have_first_ = false, finished_ = false;
  Vector14d q0_ = Vector14d::Zero(), last_q_ = Vector14d::Zero();
  double t0_ = 0, last_time_ = 0;
  SampleStats compute_{2000};
};

}  // namespace

int run_controller_node(const ControllerNodeOptions& options, const std::atomic<bool>& stop) {
  ControllerNode node(options);
  return node.run(stop);
}

}  // namespace davil
