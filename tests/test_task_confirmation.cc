// A task request is acted on only when two copies agree (node/task_confirmation.h): one
// corrupted copy of our own request - episode and utime bytes flipped so that it supersedes the
// running task - must not reset the trajectory (or the sim) mid-carry.
#include <gtest/gtest.h>

#include <davil/plan_t.hpp>
#include <davil/task_request_t.hpp>

#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "arm_state_fixture.h"
#include "env/workspace.h"
#include "node/bus.h"
#include "node/rt_clock.h"
#include "node/safe_decode.h"
#include "node/task_confirmation.h"
#include "trajectory/plan_msg.h"
#include "trajectory/trajectory_node.h"

namespace davil {
namespace {

constexpr int64_t kRun = 0x7A5C0FF1;

task_request_t request(int64_t episode, int64_t utime) {
  task_request_t m = to_msg(make_task("chair", 1.0, 7, 0, episode));
  m.run_id = kRun;
  m.utime = utime;
  return m;
}

TEST(TaskConfirmation, TwoCopiesAtTwoSenderTimesConfirm) {
  TaskConfirmation c;
  EXPECT_FALSE(c.offer(request(1, 100)));
  EXPECT_TRUE(c.offer(request(1, 101)));
  // Confirmed and cleared: the next request needs its own two copies.
  EXPECT_FALSE(c.offer(request(2, 200)));
  EXPECT_TRUE(c.offer(request(2, 201)));
  EXPECT_EQ(c.unconfirmed(), 0);
}

TEST(TaskConfirmation, AByteIdenticalReplayOfTheFirstCopyDoesNot) {
  TaskConfirmation c;
  EXPECT_FALSE(c.offer(request(1, 100)));
  EXPECT_FALSE(c.offer(request(1, 100)));
  EXPECT_TRUE(c.offer(request(1, 150)));  // a resend does
}

TEST(TaskConfirmation, ACorruptedCopyHasNoTwin) {
  TaskConfirmation c;
  task_request_t bad = request(9, 500);
  bad.goal_pose[0] += 0.25;  // any field but the utime: not the same request
  EXPECT_FALSE(c.offer(bad));
  EXPECT_FALSE(c.offer(request(9, 501)));
  EXPECT_EQ(c.unconfirmed(), 1);
  EXPECT_TRUE(c.offer(request(9, 502)));
  // The pending copy of an older request is void once the task changed.
  EXPECT_FALSE(c.offer(request(10, 600)));
  c.clear();
  EXPECT_FALSE(c.offer(request(10, 601)));
}

struct Received {
  void on(const lcm::ReceiveBuffer*, const std::string&, const task_request_t* m) { got.push_back(*m); }
  void plan(const lcm::ReceiveBuffer*, const std::string&, const plan_t* m) { plans.push_back(m->episode); }
  std::vector<task_request_t> got;
  std::vector<int64_t> plans;
};

TEST(TaskConfirmation, PublishTaskSendsTheTwoCopiesThatConfirm) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  Received r;
  Subscriptions subs;
  subs.add(lcm, channel::kTaskRequest, &r, &Received::on);
  publish_task(lcm, channel::kTaskRequest, request(3, 0));
  while (lcm.handleTimeout(10) > 0) {
  }
  ASSERT_EQ(r.got.size(), 2u);
  EXPECT_NE(r.got[0].utime, r.got[1].utime);
  TaskConfirmation c;
  EXPECT_FALSE(c.offer(r.got[0]));
  EXPECT_TRUE(c.offer(r.got[1]));
}

// The trajectory node, driven directly: it plans an episode only after both copies.
TEST(TaskConfirmation, TheTrajectoryDoesNotReplanOnOneCorruptedCopy) {
  const std::string url = "udpm://239.255.76.67:7877?ttl=0";
  lcm::LCM out(url);
  ASSERT_TRUE(out.good());
  Received r;
  Subscriptions subs;
  subs.add(out, channel::kPlan, &r, &Received::plan);
  TrajectoryNodeOptions o;
  o.lcm_url = url;
  o.run_id = kRun;
  auto node = make_trajectory_node(o);
  auto pump = [&] {
    const int64_t end = monotonic_us() + 200000;
    while (monotonic_us() < end) out.handleTimeout(5);
  };
  const int64_t t0 = wall_us() - 5000000;  // sender times in the past, later ones still allowed
  test::deliver(*node, channel::kTaskRequest, request(1, t0));
  test::deliver(*node, channel::kArmState, test::arm_state(kRun, 1, 0, t0 + 10));
  pump();
  EXPECT_TRUE(r.plans.empty()) << "planned on one copy";
  test::deliver(*node, channel::kTaskRequest, request(1, t0 + 20));
  test::deliver(*node, channel::kArmState, test::arm_state(kRun, 1, 0, t0 + 30));
  pump();
  ASSERT_FALSE(r.plans.empty());
  EXPECT_EQ(r.plans.back(), 1);
  // One corrupted copy of that request: episode 9, a utime that supersedes. No plan for 9.
  test::deliver(*node, channel::kTaskRequest, request(9, wall_us()));
  test::deliver(*node, channel::kArmState, test::arm_state(kRun, 9, 0, wall_us()));
  pump();
  for (int64_t e : r.plans) EXPECT_EQ(e, 1) << "a single copy replaced the running task";
  // Its twin (the sender's second copy) does start episode 9.
  test::deliver(*node, channel::kTaskRequest, request(9, wall_us()));
  test::deliver(*node, channel::kArmState, test::arm_state(kRun, 9, 0, wall_us()));
  pump();
  EXPECT_EQ(r.plans.back(), 9);
}

}  // namespace
}  // namespace davil
