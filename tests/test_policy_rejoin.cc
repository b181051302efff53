// A policy_server (re)started part way through an episode: its decisions go on from the K the
// controller holds (its 10 Hz status) and with the decisions counted from the episode's start,
// as the in-process run's would, instead of from the policy's initial K. With the one-bin step
// limit, a restart from the initial K would otherwise jump K by several bins mid-carry. The
// node runs in this process (LcmNode::deliver) and publishes on its own port (ttl=0).
#include <gtest/gtest.h>

#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/stiffness_t.hpp>

#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "arm_state_fixture.h"
#include "env/trainer.h"
#include "env/workspace.h"
#include "node/bus.h"
#include "node/rt_clock.h"
#include "policy/policy_core.h"
#include "policy_server/policy_node.h"
#include "trajectory/grasp_table.h"
#include "trajectory/plan_msg.h"

namespace davil {
namespace {

constexpr int64_t kRun = 0x7E501A;

using test::deliver;

arm_state_t state(int64_t episode, int64_t tick) { return test::arm_state(kRun, episode, tick, wall_us()); }

plan_t plan_msg(int64_t episode) {
  Task task = make_task("crate", 1.0, 4);
  task.episode = episode;
  std::array<Pose, 2> tools;
  tools[0].p << 0.3, 0.45, 0.49;
  tools[1].p << 0.3, -0.45, 0.49;
  tools[0].q = tools[1].q = Eigen::Quaterniond(0, 1, 0, 0);
  plan_t m = to_msg(make_plan(task, GraspTable::load(GraspTable::default_path()), tools));
  m.run_id = kRun;
  m.utime = wall_us();
  return m;
}

int index_of(const std::vector<double>& v, double k) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] == k) return int(i);
  return -1;
}

TEST(PolicyRejoin, TheDecisionsAreCountedFromTheEpisodesStart) {
  TrainConfig cfg = TrainConfig::load(default_train_config_path());  // 20 Hz: every 50 ticks
  PolicyCore core(Policy(new_policy_file(cfg, 3)), true);
  core.rejoin(1000, core.k_prev());
  EXPECT_EQ(core.decisions(), 20);  // ticks 0, 50, ..., 950
  core.rejoin(1001, core.k_prev());
  EXPECT_EQ(core.decisions(), 21);
  core.rejoin(0, core.k_prev());
  EXPECT_EQ(core.decisions(), 0);
  core.rejoin(10, (Vector6d() << 50000, 50000, 50000, 5000, 5000, 5000).finished());  // off the bins: the nearest
  EXPECT_EQ(core.k_prev()[0], 51200);
  EXPECT_EQ(core.k_prev()[3], 5120);
}

TEST(PolicyRejoin, ARestartedServerDecidesFromTheControllersK) {
  TrainConfig cfg = TrainConfig::load(default_train_config_path());
  ASSERT_EQ(cfg.stiffness_step_bins, 1);
  cfg.init_bin_spread = 0;  // a flat head: the greedy bin lies anywhere, so the limit shows
  rl::PolicyFile f = new_policy_file(cfg, 7);
  f.kind = "policy";
  const std::string path = testing::TempDir() + "rejoin_policy.bin";
  rl::save_policy_file(path, f);
  const Policy p = Policy::load(path);

  const std::string url = "udpm://239.255.76.67:7876?ttl=0";
  lcm::LCM out(url);
  std::vector<stiffness_t> got;
  struct Sink {
    std::vector<stiffness_t>* got;
    void on(const lcm::ReceiveBuffer*, const std::string&, const stiffness_t* m) { got->push_back(*m); }
  } sink{&got};
  out.subscribe(channel::kStiffness, &Sink::on, &sink);
  auto wait_for = [&](size_t n) {
    const int64_t end = monotonic_us() + 2000000;
    while (got.size() < n && monotonic_us() < end) out.handleTimeout(5);
  };
  PolicyNodeOptions o;
  o.lcm_url = url;
  o.source = StiffnessSourceKind::kPolicy;
  o.policy_file = path;
  o.run_id = kRun;
  auto node = make_policy_node(o);

  // Episode 1, joined at tick 1000, the controller holding 51200 N/m / 5120 Nm/rad.
  controller_status_t st{};
  st.utime = wall_us();
  st.run_id = kRun;
  st.episode = 1;
  st.state_tick = 990;
  for (int a = 0; a < 2; ++a)
    for (int i = 0; i < 6; ++i) st.k[a][i] = i < 3 ? 51200 : 5120;
  deliver(*node, channel::kControllerStatus10Hz, st);
  deliver(*node, channel::kPlan, plan_msg(1));
  deliver(*node, channel::kArmState, state(1, 1000));
  wait_for(1);
  ASSERT_EQ(got.size(), 1u) << "no decision at the first decision tick seen";
  for (int i = 0; i < 6; ++i) {
    const auto& v = p.file().bin_values[i];
    EXPECT_LE(std::abs(index_of(v, got[0].k[0][i]) - index_of(v, i < 3 ? 51200 : 5120)), 1)
        << "axis " << i << ": K " << got[0].k[0][i] << " is not within a bin of the controller's";
  }

  // Episode 2, joined at tick 500 with no status of it: from the policy's initial K.
  deliver(*node, channel::kPlan, plan_msg(2));
  deliver(*node, channel::kArmState, state(2, 500));
  wait_for(2);
  ASSERT_EQ(got.size(), 2u);
  const Vector6d k0 = p.initial_k();
  for (int i = 0; i < 6; ++i) {
    const auto& v = p.file().bin_values[i];
    EXPECT_LE(std::abs(index_of(v, got[1].k[0][i]) - index_of(v, k0[i])), 1) << "axis " << i;
  }
}

}  // namespace
}  // namespace davil
