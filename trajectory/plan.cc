#include "trajectory/plan.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "trajectory/quintic.h"

namespace davil {

const char* stage_name(int stage) {
  switch (stage) {
    case kGrasp: return "grasp";
    case kPick: return "pick";
    case kPlace: return "place";
    case kSettle: return "settle";
    case kDone: return "done";
  }
  return "none";
}

namespace {
bool finite(const Pose& p) { return p.p.allFinite() && p.q.coeffs().allFinite() && p.q.norm() > 0.5; }
}  // namespace

Pose Plan::pregrasp(int arm) const {
  const Pose& g = arm == 0 ? grasp.left : grasp.right;
  Pose back = g;
  back.p = g.p - pregrasp_offset * (g.q * Eigen::Vector3d::UnitZ());
  // Grasp poses are in the object frame; the object sits at its start pose during grasping.
  return phases.front().start * back;
}

Plan make_plan(const Task& task, const GraspTable& grasps, const std::array<Pose, 2>& start_tool,
               const PlanTiming& timing) {
  if (!finite(task.start) || !finite(task.goal)) throw std::invalid_argument("task start or goal pose is not finite");
  if (!(task.mass > 0)) throw std::invalid_argument("task mass must be positive");
  if (std::isinf(task.waypoint_z) || std::abs(task.waypoint_z - task.start.p.z()) > 2.0)
    throw std::invalid_argument("task waypoint_z must be NaN (drawn) or within 2 m of the start height");
  if (!(timing.lift >= 0) || !(timing.lift_time >= 0) || !(timing.lift_time < timing.pick))
    throw std::invalid_argument("plan timing: lift (m) and lift_time (s) must be >= 0, and lift_time shorter than the pick");
  Plan plan;
  plan.episode = task.episode;
  plan.object = task.object;
  plan.mass = task.mass;
  plan.grasp_pair = task.grasp_pair;
  plan.grasp = grasps.pair(task.object, task.grasp_pair);
  plan.start_tool = start_tool;
  plan.pregrasp_offset = timing.pregrasp_offset;

  Pose waypoint;
  waypoint.p = 0.5 * (task.start.p + task.goal.p);
  if (std::isfinite(task.waypoint_z)) {
    waypoint.p.z() = task.waypoint_z;
  } else {
    std::mt19937_64 rng(uint64_t(task.seed));
    waypoint.p.z() = task.start.p.z() + std::uniform_real_distribution<double>(timing.waypoint_rise_min, timing.waypoint_rise_max)(rng);
  }
  waypoint.q = task.start.q.slerp(0.5, task.goal.q).normalized();

  std::array<double, 2> open{timing.open_width, timing.open_width}, closed{0.0, 0.0};
  std::array<double, 2> force{timing.grip_force, timing.grip_force};
  double t = 0;
  auto add = [&](int stage, int phase, double T, const Pose& a, const Pose& b, const std::array<double, 2>& w) {
    PlanPhase p;
    p.stage = stage;
    p.phase = phase;
    p.t_start = t;
    p.t_end = t + T;
    p.start = a;
    p.end = b;
    p.finger_width = w;
    p.finger_force = force;
    plan.phases.push_back(p);
    t += T;
  };
  add(kGrasp, kMove, timing.move, task.start, task.start, open);
  add(kGrasp, kApproach, timing.approach, task.start, task.start, open);
  add(kGrasp, kClose, timing.close, task.start, task.start, closed);
  const double lift = std::min(timing.lift, waypoint.p.z() - task.start.p.z());
  if (lift > 0 && timing.lift_time > 0) {
    Pose lifted = task.start;
    lifted.p.z() += lift;
    add(kPick, kLift, timing.lift_time, task.start, lifted, closed);
    add(kPick, kToWaypoint, timing.pick - timing.lift_time, lifted, waypoint, closed);
  } else {
    add(kPick, kLift, timing.pick, task.start, waypoint, closed);
  }
  add(kPlace, 0, timing.place, waypoint, task.goal, closed);
  add(kSettle, 0, timing.settle, task.goal, task.goal, closed);
  return plan;
}

void Plan::sample(double t, PlanSample* out) const {
  // Phase covering t (the last one after the end).
  size_t i = 0;
  while (i + 1 < phases.size() && t >= phases[i].t_end) ++i;
  const PlanPhase& ph = phases[i];
  out->stage = ph.stage;
  out->phase = ph.phase;
  out->done = t >= duration();
  if (out->done) out->stage = kDone;
  out->finger_width = ph.finger_width;
  out->finger_force = ph.finger_force;
  Scaling s = quintic(t - ph.t_start, ph.t_end - ph.t_start);
  out->object = interpolate(ph.start, ph.end, s.s, s.ds, s.dds);
  out->grasped = ph.stage >= kPick;
  for (int a = 0; a < 2; ++a) {
    const Pose& g = a == 0 ? grasp.left : grasp.right;
    if (ph.stage != kGrasp || ph.phase == kClose) {
      out->ee[a] = attached(out->object, g);
    } else if (ph.phase == kMove) {
      out->ee[a] = interpolate(start_tool[a], pregrasp(a), s.s, s.ds, s.dds);
    } else {
      out->ee[a] = interpolate(pregrasp(a), ph.start * g, s.s, s.ds, s.dds);
    }
  }
}

Pose sample_goal(const Pose& start, uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> ux(0.40, 0.60), uy(-0.12, 0.12), uyaw(-M_PI / 12, M_PI / 12);
  Pose g;
  g.p = Eigen::Vector3d(ux(rng), uy(rng), start.p.z());
  g.q = (Eigen::Quaterniond(Eigen::AngleAxisd(uyaw(rng), Eigen::Vector3d::UnitZ())) * start.q).normalized();
  return g;
}

}  // namespace davil
