// sim_server as a separate process, driven over LCM by this test acting as the controller
// (each test on its own port, ttl=0 so nothing leaves the host).
#include <gtest/gtest.h>

#include <davil/arm_state_t.hpp>
#include <davil/torque_command_t.hpp>

#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <limits>

#include "child_process.h"
#include "controller/dual_arm_model.h"
#include "node/bus.h"

namespace davil {
namespace {

using test::ChildProcess;

struct Client {
  explicit Client(const std::string& url) : lcm(url) {
    lcm.subscribe(channel::kArmState, &Client::on_state, this);
    cmd.num_joints = 14;
    cmd.tau.assign(14, 0.0);
    for (int a = 0; a < 2; ++a) {
      cmd.finger_width[a] = 0.08;
      cmd.finger_force[a] = 70;
    }
  }
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    last = *s;
    ++received;
    fresh = true;
  }
  // Waits up to timeout_ms for the next state message.
  bool next(int timeout_ms) {
    fresh = false;
    int64_t end = monotonic_us() + timeout_ms * 1000;
    while (!fresh && monotonic_us() < end) lcm.handleTimeout(5);
    return fresh;
  }
  void answer(const Vector14d& tau) {
    cmd.seq++;
    cmd.state_tick = last.tick;
    cmd.run_id = last.run_id;  // the sim's run: a command of any other run is ignored
    for (int i = 0; i < 14; ++i) cmd.tau[i] = tau[i];
    lcm.publish(channel::kTorqueCmd, &cmd);
  }
  Vector14d hold_torque() {
    Vector14d q, qd;
    for (int i = 0; i < 14; ++i) {
      q[i] = last.q[i];
      qd[i] = last.qd[i];
    }
    return model.bias(q, qd, {last.finger_width[0], last.finger_width[1]});
  }
  lcm::LCM lcm;
  DualArmModel model;
  arm_state_t last{};
  torque_command_t cmd{};
  int64_t received = 0;
  bool fresh = false;
};

TEST(SimServerLcm, LockstepRunsTwoThousandTicksAndRejectsNaN) {
  const std::string url = "udpm://239.255.76.67:7811?ttl=0";
  ChildProcess sim({SIM_SERVER_BIN, "--lcm-url", url, "--lockstep", "--object", "crate", "--timeout-ms", "5000"});
  Client c(url);
  ASSERT_TRUE(c.next(5000)) << "no state from sim_server";
  ASSERT_EQ(c.last.tick, 0);
  int64_t expected = 0, repeated = 0, lost = 0;
  bool nan_checked = false;
  while (expected < 2000) {
    if (expected == 1000 && !nan_checked) {
      // A NaN answer is rejected: the sim republishes the same tick with the count raised.
      Vector14d bad = c.hold_torque();
      bad[10] = std::numeric_limits<double>::quiet_NaN();
      c.answer(bad);
      ASSERT_TRUE(c.next(2000));
      EXPECT_EQ(c.last.tick, 1000);
      EXPECT_EQ(c.last.commands_rejected, 1);
      nan_checked = true;
    }
    c.answer(c.hold_torque());
    ASSERT_TRUE(c.next(2000)) << "sim stalled after tick " << expected;
    if (c.last.tick == expected) ++repeated;
    else if (c.last.tick != expected + 1) ++lost;
    expected = c.last.tick;
  }
  EXPECT_EQ(repeated, 0);
  EXPECT_EQ(lost, 0);
  EXPECT_EQ(c.last.commands_applied, 2000);
  EXPECT_EQ(c.last.commands_rejected, 1);
  EXPECT_FALSE(c.last.fallback);
  EXPECT_NEAR(c.last.sim_time, 2.0, 1e-9);
  EXPECT_TRUE(sim.running());
  EXPECT_EQ(sim.stop(), 0);  // clean exit on SIGTERM
}

TEST(SimServerLcm, LockstepTimesOutWithAClearError) {
  const std::string url = "udpm://239.255.76.67:7812?ttl=0";
  ChildProcess sim({SIM_SERVER_BIN, "--lcm-url", url, "--lockstep", "--timeout-ms", "300"});
  EXPECT_EQ(sim.wait_exit(5000), 3);
}

TEST(SimServerLcm, RealTimeFallsBackWithin25msWhenTheClientStops) {
  const std::string url = "udpm://239.255.76.67:7813?ttl=0";
  ChildProcess sim({SIM_SERVER_BIN, "--lcm-url", url, "--object", "stool"});
  Client c(url);
  ASSERT_TRUE(c.next(5000));
  int64_t last_answered = -1;
  int64_t start = monotonic_us();
  while (monotonic_us() - start < 500000) {
    if (!c.next(100)) continue;
    c.answer(c.hold_torque());
    last_answered = c.last.tick;
  }
  ASSERT_GE(last_answered, 0);
  EXPECT_FALSE(c.last.fallback) << "sim in fallback while commands were flowing";
  // Client goes silent: find the first state reported in fallback.
  int64_t fallback_tick = -1;
  while (fallback_tick < 0 && c.next(1000))
    if (c.last.fallback) fallback_tick = c.last.tick;
  ASSERT_GE(fallback_tick, 0) << "sim never fell back";
  EXPECT_LE(fallback_tick - last_answered, 25);
  std::printf("last command answered tick %lld, fallback from tick %lld (%lld ms later)\n",
              (long long)last_answered, (long long)fallback_tick, (long long)(fallback_tick - last_answered));
  EXPECT_EQ(sim.stop(), 0);
}

}  // namespace
}  // namespace davil
