// lcm_pingpong: the messaging floor of the 1 kHz loop (bench/latency_floor.sh). `--role ping`
// paces itself like sim_server (absolute 1 ms deadlines, RtClock): each tick it publishes an
// ARM_STATE-sized arm_state_t, then handles replies until the next deadline; `--role pong`
// answers each with a TORQUE_CMD-sized torque_command_t at once, computing nothing. The ping
// prints the state->reply latency percentiles and its late ticks, the same measures sim_server
// prints for the process group, so the two compare directly.
#include <davil/arm_state_t.hpp>
#include <davil/torque_command_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <vector>

#include "node/bus.h"
#include "node/flags.h"
#include "node/process.h"
#include "node/realtime.h"
#include "node/rt_clock.h"
#include "node/stats.h"

namespace {

struct Ping {
  std::vector<int64_t> sent_us;  // by tick
  davil::SampleStats latency{200000};
  void on_reply(const lcm::ReceiveBuffer*, const std::string&, const davil::torque_command_t* c) {
    if (c->state_tick < 0 || c->state_tick >= int64_t(sent_us.size()) || sent_us[size_t(c->state_tick)] == 0) return;
    latency.add(double(davil::monotonic_us() - sent_us[size_t(c->state_tick)]));
    sent_us[size_t(c->state_tick)] = 0;  // one reply per state
  }
};

struct Pong {
  lcm::LCM* lcm;
  davil::torque_command_t cmd{};
  int64_t last_us = 0;
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const davil::arm_state_t* s) {
    cmd.seq++;
    cmd.state_tick = s->tick;
    cmd.utime = davil::wall_us();
    lcm->publish(davil::channel::kTorqueCmd, &cmd);
    last_us = davil::monotonic_us();
  }
};

}  // namespace

int main(int argc, char** argv) {
  davil::Flags flags("lcm_pingpong", "Raw LCM ping-pong at 1 kHz with ARM_STATE and TORQUE_CMD-sized messages.");
  flags.add("role", "", "ping (paced sender, prints the figures) or pong (answers)");
  flags.add("lcm-url", "udpm://239.255.76.67:7862?ttl=0", "LCM bus");
  flags.add("seconds", "10", "ping: how long to run; pong: exits this long after the last state");
  davil::add_realtime_flags(flags);
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  return davil::run_process("lcm_pingpong", [&](const std::atomic<bool>& stop) {
    const std::string role = flags.str("role");
    if (role != "ping" && role != "pong") throw std::invalid_argument("--role must be ping or pong");
    davil::realtime_from_flags(flags, "lcm_pingpong");
    lcm::LCM lcm(flags.str("lcm-url"));
    davil::require_good(lcm, flags.str("lcm-url"));
    const int64_t seconds = flags.integer("seconds", 1, 200);  // the latency buffer holds 200,000 replies
    if (role == "pong") {
      Pong pong{&lcm};
      pong.cmd.num_joints = 14;
      pong.cmd.tau.assign(14, 0.0);
      lcm.subscribe(davil::channel::kArmState, &Pong::on_state, &pong);
      const int64_t start = davil::monotonic_us();
      while (!stop) {
        davil::handle_either(lcm, lcm, 100000);
        const int64_t since = davil::monotonic_us() - (pong.last_us ? pong.last_us : start);
        if (since > (pong.last_us ? seconds : 30) * 1000000) break;
      }
      return 0;
    }
    Ping ping;
    const int64_t ticks = seconds * 1000;
    ping.sent_us.assign(size_t(ticks), 0);
    lcm.subscribe(davil::channel::kTorqueCmd, &Ping::on_reply, &ping);
    davil::arm_state_t s{};
    s.num_joints = 14;
    s.q.assign(14, 0.1);
    s.qd.assign(14, 0.0);
    s.tau.assign(14, 1.0);
    // Wait (up to 5 s) for the pong: states nobody answers would count as lost.
    for (int i = 0; i < 500 && ping.latency.count() == 0; ++i) {
      s.tick = 0;
      ping.sent_us[0] = davil::monotonic_us();
      lcm.publish(davil::channel::kArmState, &s);
      davil::handle_either(lcm, lcm, 10000);
    }
    if (ping.latency.count() == 0) throw std::runtime_error("no pong answered on " + flags.str("lcm-url"));
    ping.latency.clear();
    davil::RtClock clock(1000000);
    for (int64_t tick = 1; tick < ticks && !stop; ++tick) {
      s.tick = tick;
      s.utime = davil::wall_us();
      ping.sent_us[size_t(tick)] = davil::monotonic_us();
      lcm.publish(davil::channel::kArmState, &s);
      clock.wait_next([&](int64_t timeout_us) { davil::handle_either(lcm, lcm, timeout_us); });
    }
    std::printf("ping-pong: %lld ticks, %lld late, %zu replies; state->reply latency: p50 %.0f us, p99 %.0f us, "
                "p99.9 %.0f us, max %.0f us\n",
                (long long)ticks - 1, (long long)clock.late_ticks(), ping.latency.count(), ping.latency.percentile(0.5),
                ping.latency.percentile(0.99), ping.latency.percentile(0.999), ping.latency.max());
    return 0;
  });
}
