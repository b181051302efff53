// Plans and tasks cross LCM bit for bit: a plan rebuilt from its message samples to exactly the
// same references as the original, and malformed messages are rejected with a named field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "trajectory/plan_msg.h"

namespace davil {
namespace {

TEST(PlanMsg, RoundTripIsExact) {
  GraspTable grasps = GraspTable::load(GraspTable::default_path());
  Task task;
  task.episode = 3;
  task.object = "monitor";
  task.mass = 2.5;
  task.start.p << 0.5, 0, 0;
  task.goal = sample_goal(task.start, 11);
  task.seed = 11;
  task.grasp_pair = 1;
  Task t2 = from_msg(to_msg(task));
  EXPECT_EQ(std::memcmp(task.goal.q.coeffs().data(), t2.goal.q.coeffs().data(), 4 * sizeof(double)), 0);
  EXPECT_EQ(t2.object, task.object);
  std::array<Pose, 2> tools;
  tools[0].p << 0.3, 0.45, 0.49;
  tools[1].p << 0.3, -0.45, 0.49;
  tools[0].q = tools[1].q = Eigen::Quaterniond(0, 1, 0, 0);
  Plan a = make_plan(t2, grasps, tools);
  plan_t m = to_msg(a);
  // Encode and decode as LCM would.
  std::vector<uint8_t> buf(m.getEncodedSize());
  ASSERT_EQ(m.encode(buf.data(), 0, int(buf.size())), int(buf.size()));
  plan_t back;
  ASSERT_EQ(back.decode(buf.data(), 0, int(buf.size())), int(buf.size()));
  Plan b = from_msg(back);
  for (double t = 0; t < a.duration() + 0.5; t += 0.0371) {
    PlanSample sa, sb;
    a.sample(t, &sa);
    b.sample(t, &sb);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(sa.ee[k].pose.p, sb.ee[k].pose.p) << t;
      EXPECT_EQ(sa.ee[k].pose.q.coeffs(), sb.ee[k].pose.q.coeffs()) << t;
      EXPECT_EQ(sa.ee[k].twist, sb.ee[k].twist) << t;
    }
    EXPECT_EQ(sa.stage, sb.stage);
    EXPECT_EQ(sa.finger_width, sb.finger_width);
  }
}

TEST(PlanMsg, MalformedPlansAreRejected) {
  plan_t m{};
  m.num_stages = 0;
  EXPECT_THROW(from_msg(m), std::invalid_argument);
  m.num_stages = 1;
  m.stages.resize(1);
  m.stages[0].start_pose[3] = m.stages[0].end_pose[3] = 1;
  m.grasp_left[3] = m.grasp_right[3] = m.start_tool_left[3] = m.start_tool_right[3] = 1;
  EXPECT_NO_THROW(from_msg(m));
  m.start_tool_right[1] = std::nan("");
  try {
    from_msg(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("start_tool_right"), std::string::npos) << e.what();
  }
  m.start_tool_right[1] = 0;
  m.stages[0].end_pose[3] = 2;  // not a unit quaternion
  EXPECT_THROW(from_msg(m), std::invalid_argument);
}

}  // namespace
}  // namespace davil
