#include "trajectory/trajectory_node.h"

#include <davil/arm_state_t.hpp>

#include <cmath>
#include <cstdio>
#include <optional>

#include "node/bus.h"
#include "node/health.h"
#include "node/run_id.h"
#include "trajectory/plan_msg.h"

namespace davil {

namespace {

class TrajectoryNode {
 public:
  explicit TrajectoryNode(const TrajectoryNodeOptions& o)
      : run_(o.run_id), lcm_(o.lcm_url), health_(lcm_, "trajectory"),
        grasps_(GraspTable::load(o.grasps_path.empty() ? GraspTable::default_path() : o.grasps_path)) {
    require_good(lcm_, o.lcm_url);
    lcm_.subscribe(channel::kTaskRequest, &TrajectoryNode::on_task, this);
    lcm_.subscribe(channel::kArmState, &TrajectoryNode::on_state, this);
  }

  int run(const std::atomic<bool>& stop) {
    while (!stop) {
      lcm_.handleTimeout(20);
      health_.msg().run_id = run_.id();
      health_.msg().foreign_messages = run_.rejected();
      health_.tick(seq_);
      if (plan_ && monotonic_us() - last_publish_ > 500000) publish();
    }
    return 0;
  }

 private:
  void on_task(const lcm::ReceiveBuffer*, const std::string&, const task_request_t* m) {
    if (!run_.accept(m->run_id, "trajectory")) return;
    if (task_ && task_->episode == m->episode) return;  // repeated request
    Task t = from_msg(*m);
    try {
      grasps_.pair(t.object, t.grasp_pair);  // unknown object or pair: say so now
      if (!std::isfinite(t.mass) || t.mass <= 0) throw std::invalid_argument("mass is not a positive number");
    } catch (const std::exception& e) {
      health_.error(std::string("task rejected: ") + e.what());
      std::fprintf(stderr, "trajectory: task for episode %lld rejected: %s\n", (long long)t.episode, e.what());
      return;
    }
    task_ = t;
    plan_.reset();
  }

  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    // The first state of the episode (tick 0 unless it was lost in real-time mode) gives the
    // hands' start poses.
    if (!run_.accept(s->run_id, "trajectory") || !task_ || plan_ || s->episode != task_->episode) return;
    try {
      std::array<Pose, 2> tools{Pose::from7(s->tool_pose[0]), Pose::from7(s->tool_pose[1])};
      plan_ = to_msg(make_plan(*task_, grasps_, tools));
      health_.ok();
      std::fprintf(stderr, "trajectory: episode %lld: plan for %s, %.1f s\n", (long long)task_->episode,
                   task_->object.c_str(), plan_->stages.back().t_end);
      publish();
    } catch (const std::exception& e) {
      health_.error(std::string("task rejected: ") + e.what());
      std::fprintf(stderr, "trajectory: task for episode %lld rejected: %s\n", (long long)task_->episode, e.what());
      task_.reset();
    }
  }

  void publish() {
    plan_->utime = wall_us();
    plan_->seq = ++seq_;
    plan_->run_id = run_.id();
    lcm_.publish(channel::kPlan, &*plan_);
    last_publish_ = monotonic_us();
  }

  RunFilter run_;  // our group: task requests and states of any other run are ignored
  lcm::LCM lcm_;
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

}  // namespace davil
