// A lost answer in lockstep: the sim republishes the state it waits on (every 50 ms) until an
// answer arrives. The controller and the policy_server send their answer to that state again,
// byte for byte, and no more often than every 10 ms, so a copy of a state (a replay flood) is
// not amplified and never gets an answer to a state that is not the head of the stream. Each
// node runs in this process (LcmNode::deliver) and publishes on its own port (ttl=0).
#include <gtest/gtest.h>

#include <davil/arm_state_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/torque_command_t.hpp>

#include <chrono>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <thread>
#include <vector>

#include "arm_state_fixture.h"
#include "controller/controller_node.h"
#include "node/bus.h"
#include "node/rt_clock.h"
#include "policy_server/policy_node.h"

namespace davil {
namespace {

constexpr int64_t kRun = 0x51D0A11CE;

arm_state_t state(int64_t tick, int64_t utime, double q0 = 0.1) { return test::arm_state(kRun, 1, tick, utime, q0); }

// Everything published on one channel, as raw bytes.
struct Listener {
  Listener(const std::string& url, const std::string& channel) : lcm(url) { lcm.subscribe(channel, &Listener::on, this); }
  void on(const lcm::ReceiveBuffer* rb, const std::string&) {
    const auto* p = static_cast<const uint8_t*>(rb->data);
    got.emplace_back(p, p + rb->data_size);
  }
  // What arrives within ms.
  void pump(int ms) {
    const int64_t end = monotonic_us() + ms * 1000;
    while (monotonic_us() < end) lcm.handleTimeout(2);
  }
  // Until n messages have arrived, at most ms.
  void wait_for(size_t n, int ms) {
    const int64_t end = monotonic_us() + ms * 1000;
    while (got.size() < n && monotonic_us() < end) lcm.handleTimeout(2);
  }
  lcm::LCM lcm;
  std::vector<std::vector<uint8_t>> got;
};

void deliver(LcmNode& node, const arm_state_t& s) { test::deliver(node, channel::kArmState, s); }

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

TEST(LostAnswer, TheControllerSendsItsCommandAgainForARepublishedHeadOnly) {
  const std::string url = "udpm://239.255.76.67:7874?ttl=0";
  Listener out(url, channel::kTorqueCmd);
  ControllerNodeOptions o;
  o.lcm_url = url;
  o.mode = ControlMode::kHold;  // answers without a plan; the answer path is the same
  o.run_id = kRun;
  auto node = make_controller_node(o);
  const int64_t t0 = wall_us();
  const arm_state_t s5 = state(5, t0);

  deliver(*node, s5);
  out.wait_for(1, 1000);
  ASSERT_EQ(out.got.size(), 1u) << "no answer to the first state";
  torque_command_t first;
  ASSERT_GT(first.decode(out.got[0].data(), 0, int(out.got[0].size())), 0);
  EXPECT_EQ(first.state_tick, 5);

  // A burst of 200 copies (a flood): at most one resend per 10 ms of the burst.
  const int64_t b0 = monotonic_us();
  for (int i = 0; i < 200; ++i) deliver(*node, s5);
  const size_t allowed = 2 + size_t((monotonic_us() - b0) / 10000);
  out.pump(30);
  const size_t after_burst = out.got.size();
  EXPECT_LE(after_burst, allowed) << "a burst of copies of the state was answered copy for copy";

  sleep_ms(15);
  deliver(*node, s5);  // the sim's republish: the same bytes go out again
  out.wait_for(after_burst + 1, 1000);
  ASSERT_EQ(out.got.size(), after_burst + 1) << "a republished state got no answer: lockstep would stall";
  EXPECT_EQ(out.got.back(), out.got[0]) << "the resent answer differs from the first";

  sleep_ms(15);
  deliver(*node, state(5, t0, 0.2));  // the same tick with other values: not ours, never answered
  out.pump(30);
  EXPECT_EQ(out.got.size(), after_burst + 1);

  deliver(*node, state(6, t0 + 1000));  // the stream goes on
  out.wait_for(after_burst + 2, 1000);
  ASSERT_EQ(out.got.size(), after_burst + 2);
  torque_command_t next;
  ASSERT_GT(next.decode(out.got.back().data(), 0, int(out.got.back().size())), 0);
  EXPECT_EQ(next.state_tick, 6);

  sleep_ms(15);
  deliver(*node, s5);  // a copy of a past state: not the head, no answer
  out.pump(30);
  EXPECT_EQ(out.got.size(), after_burst + 2) << "a copy of a past state was answered";
}

TEST(LostAnswer, ThePolicyServerSendsItsDecisionAgainForARepublishedDecisionState) {
  const std::string url = "udpm://239.255.76.67:7875?ttl=0";
  Listener out(url, channel::kStiffness);
  PolicyNodeOptions o;
  o.lcm_url = url;
  o.source = StiffnessSourceKind::kFixed;
  o.rate_hz = 50;  // a decision every 20 ticks
  o.run_id = kRun;
  auto node = make_policy_node(o);
  const int64_t t0 = wall_us();
  const arm_state_t s20 = state(20, t0);

  deliver(*node, s20);
  out.wait_for(1, 1000);
  ASSERT_EQ(out.got.size(), 1u) << "no decision at a decision tick";
  const int64_t b0 = monotonic_us();
  for (int i = 0; i < 200; ++i) deliver(*node, s20);
  const size_t allowed = 2 + size_t((monotonic_us() - b0) / 10000);
  out.pump(30);
  const size_t after_burst = out.got.size();
  EXPECT_LE(after_burst, allowed) << "a burst of copies of the state was answered copy for copy";
  sleep_ms(15);
  deliver(*node, s20);
  out.wait_for(after_burst + 1, 1000);
  ASSERT_EQ(out.got.size(), after_burst + 1) << "a republished decision state got no decision: an awaiting controller would stall";
  EXPECT_EQ(out.got.back(), out.got[0]);

  deliver(*node, state(21, t0 + 1000));  // not a decision tick: no decision, and none resent for it
  sleep_ms(15);
  deliver(*node, state(21, t0 + 1000));
  out.pump(50);
  EXPECT_EQ(out.got.size(), after_burst + 1) << "a decision was sent for a tick that has none";
}

}  // namespace
}  // namespace davil
