#include "sim_server/sim_core.h"

#include <stdexcept>

namespace davil {

SimCore::SimCore(SceneConfig config, const ArmCondition& condition, int64_t stale_ticks)
    : condition_(condition), stale_ticks_(stale_ticks), noise_(condition) {
  load(std::move(config));
  measure();
}

void SimCore::load(SceneConfig config) {
  config.joint_friction = condition_.joint_friction;
  auto scene = std::make_unique<Scene>(config);  // throws before anything is replaced
  GuardLimits l = GuardLimits::for_scene(*scene);
  l.stale_ticks = stale_ticks_;
  l.delay_ticks = condition_.delay_ticks;
  scene_ = std::move(scene);
  guard_ = std::make_unique<CommandGuard>(l);
}

void SimCore::set_condition(const ArmCondition& condition) {
  const bool friction = condition.joint_friction != condition_.joint_friction;
  const bool delay = condition.delay_ticks != condition_.delay_ticks;
  condition_ = condition;
  noise_ = MeasurementNoise(condition);
  if (friction) {
    load(scene_->config());
  } else if (delay) {
    GuardLimits l = guard_->limits();
    l.delay_ticks = condition.delay_ticks;
    guard_ = std::make_unique<CommandGuard>(l);
  }
}

void SimCore::select(const std::string& object, double mass) {
  const SceneConfig& c = scene_->config();
  if (object == c.object && mass == c.mass) return;
  SceneConfig next = c;
  next.object = object;
  next.mass = mass;
  load(next);
}

void SimCore::start(const std::string& object, double mass, const Eigen::Matrix<double, 7, 1>& object_pose, uint64_t seed) {
  if (!(object_pose.allFinite() && object_pose.tail<4>().norm() > 0.5))
    throw std::invalid_argument("start pose of the object is not a finite pose with a unit quaternion");
  select(object, mass);
  StartState s = scene_->standard_start();
  s.object_pose = object_pose;
  scene_->reset(s);
  guard_->reset();
  noise_.reset(seed);
  measure();
}

void SimCore::step() {
  // The driver's fallback holds with its own joint readings, not the reported (noised) ones.
  scene_->step(guard_->input(scene_->tick(), scene_->bias(), scene_->joint_positions(), scene_->joint_velocities()));
  measure();
}

void SimCore::measure() {
  measured_ = scene_->state();
  noise_.apply(&measured_);
}

}  // namespace davil
