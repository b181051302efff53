#include "trajectory/trajectory_node.h"

#include <davil/arm_state_t.hpp>

#include <cmath>
#include <cstdio>
#include <optional>

#include "node/bus.h"
#include "node/health.h"
#include "node/run_id.h"
#include "node/sender_time.h"
#include "node/task_confirmation.h"
#include "trajectory/plan_msg.h"

namespace davil {

namespace {

class TrajectoryNode : public LcmNode {
 public:
  explicit TrajectoryNode(const TrajectoryNodeOptions& o)
      : run_(o.run_id), lcm_(o.lcm_url), health_(lcm_, "trajectory"),
        grasps_(GraspTable::load(o.grasps_path.empty() ? GraspTable::default_path() : o.grasps_path)) {
    require_good(lcm_, o.lcm_url);
    subs_.add(lcm_, channel::kTaskRequest, this, &TrajectoryNode::on_task);
    subs_.add(lcm_, channel::kArmState, this, &TrajectoryNode::on_state);
    health_.watch(&subs_);
  }

  int run(const std::atomic<bool>& stop) override {
    while (!stop) {
      lcm_.handleTimeout(20);
      health_.msg().run_id = run_.id();
      health_.msg().foreign_messages = run_.rejected();
      health_.msg().replayed_messages = stale_tasks_;
      health_.tick(seq_);
      if (plan_ && monotonic_us() - last_publish_ > 500000) publish();
    }
    return 0;
  }

  void deliver(const std::string& channel, const void* data, int size) override {
    subs_.deliver(channel, data, size);
    drain(lcm_);
  }

 private:
  void on_task(const lcm::ReceiveBuffer*, const std::string&, const task_request_t* m) {
    if (!run_.accept(m->run_id, "trajectory")) return;
    // Episodes only advance within a run: a repeated request (resent until answered) or one of
    // an earlier episode (a replay) is dropped.
    if ((task_ && m->episode <= task_->episode) || !supersedes(m->utime, task_utime_)) {
      ++stale_tasks_;  // or a copy of an earlier request with its episode changed
      return;
    }
    if (!confirmation_.offer(*m)) return;  // one packet could be a corrupted copy: wait for its twin
    Task t = from_msg(*m);
    try {
      grasps_.pair(t.object, t.grasp_pair);  // unknown object or pair: say so now
      if (!std::isfinite(t.mass) || t.mass <= 0) throw std::invalid_argument("mass is not a positive number");
      for (int k = 0; k < 7; ++k)
        if (!std::isfinite(m->start_pose[k]) || !std::isfinite(m->goal_pose[k]))
          throw std::invalid_argument("start or goal pose is not finite");
    } catch (const std::exception& e) {
      health_.warn(std::string("task rejected: ") + e.what());
      if (++rejected_tasks_ <= 10 || rejected_tasks_ % 1000 == 0)
        std::fprintf(stderr, "trajectory: task for episode %lld rejected: %s (%lld so far)\n", (long long)t.episode, e.what(),
                     (long long)rejected_tasks_);
      return;
    }
    task_ = t;
    task_utime_ = m->utime;
    plan_.reset();
  }

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    // The first state of the episode (tick 0 unless it was lost in real-time mode) gives the
    // hands' start poses.
    if (!run_.accept(s->run_id, "trajectory") || !task_ || plan_ || s->episode != task_->episode) return;
    if (!plausible_tools(*s)) {  // a corrupt or hostile state: wait for a real one, keep the task
      health_.warn("ignored an ARM_STATE whose tool poses are not finite unit-quaternion poses within 10 m");
      return;
    }
    try {
      std::array<Pose, 2> tools{Pose::from7(s->tool_pose[0]), Pose::from7(s->tool_pose[1])};
      plan_ = to_msg(make_plan(*task_, grasps_, tools));
      health_.ok();
      std::fprintf(stderr, "trajectory: episode %lld: plan for %s, %.1f s\n", (long long)task_->episode,
                   task_->object.c_str(), plan_->stages.back().t_end);
      publish();
    } catch (const std::exception& e) {
      health_.warn(std::string("task rejected: ") + e.what());
      std::fprintf(stderr, "trajectory: task for episode %lld rejected: %s\n", (long long)task_->episode, e.what());
      task_.reset();
    }
  }

  static bool plausible_tools(const arm_state_t& s) {
    for (const auto& p : s.tool_pose) {
      for (int k = 0; k < 7; ++k)
        if (!std::isfinite(p[k]) || std::abs(p[k]) > 10) return false;
      if (std::abs(p[3] * p[3] + p[4] * p[4] + p[5] * p[5] + p[6] * p[6] - 1) > 1e-3) return false;
    }
    return true;
  }

  void publish() {
    plan_->utime = wall_us();
    plan_->seq = ++seq_;
    plan_->run_id = run_.id();
    lcm_.publish(channel::kPlan, &*plan_);
    last_publish_ = monotonic_us();
  }

  RunFilter run_;  // our group: task requests and states of any other run are ignored
  int64_t rejected_tasks_ = 0, stale_tasks_ = 0, task_utime_ = 0;
  TaskConfirmation confirmation_;
  lcm::LCM lcm_;
  Subscriptions subs_;
  HealthReporter health_;
  GraspTable grasps_;
  std::optional<Task> task_;
  std::optional<plan_t> plan_;
  int64_t seq_ = 0, last_publish_ = 0;
};

}  // namespace

int run_trajectory_node(const TrajectoryNodeOptions& options, const std::atomic<bool>& stop) {
  TrajectoryNode node(options);
  return node.run(stop);
}

std::unique_ptr<LcmNode> make_trajectory_node(const TrajectoryNodeOptions& options) { return std::make_unique<TrajectoryNode>(options); }

}  // namespace davil
