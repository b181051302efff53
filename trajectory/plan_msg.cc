#include "trajectory/plan_msg.h"

#include <cmath>
#include <stdexcept>

namespace davil {

namespace {
Pose checked(const double* v, const char* what) {
  for (int k = 0; k < 7; ++k)
    if (!std::isfinite(v[k])) throw std::invalid_argument(std::string("plan field ") + what + " is not finite");
  Pose p = Pose::raw7(v);
  if (std::abs(p.q.norm() - 1.0) > 1e-6) throw std::invalid_argument(std::string("plan field ") + what + " has a non-unit quaternion");
  return p;
}
}  // namespace

plan_t to_msg(const Plan& plan) {
  plan_t m{};
  m.episode = plan.episode;
  m.object = plan.object;
  m.object_mass = plan.mass;
  m.grasp_pair = plan.grasp_pair;
  plan.grasp.left.to7(m.grasp_left);
  plan.grasp.right.to7(m.grasp_right);
  plan.start_tool[0].to7(m.start_tool_left);
  plan.start_tool[1].to7(m.start_tool_right);
  m.pregrasp_offset = plan.pregrasp_offset;
  m.grasp_width = plan.grasp_width();
  m.num_stages = int32_t(plan.phases.size());
  for (const PlanPhase& ph : plan.phases) {
    plan_stage_t s{};
    s.stage = int8_t(ph.stage);
    s.phase = int8_t(ph.phase);
    s.t_start = ph.t_start;
    s.t_end = ph.t_end;
    ph.start.to7(s.start_pose);
    ph.end.to7(s.end_pose);
    for (int a = 0; a < 2; ++a) {
      s.finger_width[a] = ph.finger_width[a];
      s.finger_force[a] = ph.finger_force[a];
    }
    m.stages.push_back(s);
  }
  return m;
}

Plan from_msg(const plan_t& m) {
  if (m.num_stages != int32_t(m.stages.size()) || m.num_stages < 1 || m.num_stages > 64)
    throw std::invalid_argument("plan has " + std::to_string(m.num_stages) + " stages declared, " +
                                std::to_string(m.stages.size()) + " sent");
  Plan p;
  p.episode = m.episode;
  p.object = m.object;
  p.mass = m.object_mass;
  p.grasp_pair = m.grasp_pair;
  p.grasp.left = checked(m.grasp_left, "grasp_left");
  p.grasp.right = checked(m.grasp_right, "grasp_right");
  p.start_tool[0] = checked(m.start_tool_left, "start_tool_left");
  p.start_tool[1] = checked(m.start_tool_right, "start_tool_right");
  if (!std::isfinite(m.pregrasp_offset)) throw std::invalid_argument("plan pregrasp_offset is not finite");
  p.pregrasp_offset = m.pregrasp_offset;
  double t = 0;
  for (const plan_stage_t& s : m.stages) {
    PlanPhase ph;
    ph.stage = s.stage;
    ph.phase = s.phase;
    ph.t_start = s.t_start;
    ph.t_end = s.t_end;
    if (!(std::isfinite(s.t_start) && std::isfinite(s.t_end) && s.t_end >= s.t_start && s.t_start >= t - 1e-12))
      throw std::invalid_argument("plan stage times are not finite and increasing");
    t = s.t_end;
    ph.start = checked(s.start_pose, "stage start_pose");
    ph.end = checked(s.end_pose, "stage end_pose");
    for (int a = 0; a < 2; ++a) {
      ph.finger_width[a] = s.finger_width[a];
      ph.finger_force[a] = s.finger_force[a];
    }
    p.phases.push_back(ph);
  }
  return p;
}

task_request_t to_msg(const Task& t) {
  task_request_t m{};
  m.episode = t.episode;
  m.object = t.object;
  m.mass = t.mass;
  t.start.to7(m.start_pose);
  t.goal.to7(m.goal_pose);
  m.grasp_pair = t.grasp_pair;
  m.seed = t.seed;
  m.waypoint_z = t.waypoint_z;
  return m;
}

Task from_msg(const task_request_t& m) {
  Task t;
  t.episode = m.episode;
  t.object = m.object;
  t.mass = m.mass;
  t.start = Pose::raw7(m.start_pose);
  t.goal = Pose::raw7(m.goal_pose);
  t.grasp_pair = m.grasp_pair;
  t.seed = m.seed;
  t.waypoint_z = m.waypoint_z;
  return t;
}

}  // namespace davil
