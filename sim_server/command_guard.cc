#include "sim_server/command_guard.h"

#include <algorithm>
#include <cmath>

namespace davil {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kWrongSize: return "wrong joint count";
    case Verdict::kNotFinite: return "NaN or Inf";
    case Verdict::kOutOfRange: return "finger command out of range";
    case Verdict::kFromFuture: return "answers a state tick not yet published";
  }
  return "?";
}

GuardLimits GuardLimits::for_scene(const Scene& scene) {
  GuardLimits l;
  const mjModel* m = scene.model();
  for (int i = 0; i < kDof; ++i) {
    std::string n = std::string(i < kArmDof ? "l" : "r") + "_tau" + std::to_string(i % kArmDof + 1);
    int act = mj_name2id(m, mjOBJ_ACTUATOR, n.c_str());
    l.tau_max[i] = m->actuator_ctrlrange[2 * act + 1];
  }
  l.dt = scene.timestep();
  // The hold: libfranka's joint impedance example gains (k = 600 on joints 1-4, 250, 150, 50;
  // d about critical for the Panda's link inertias).
  const double k[kArmDof] = {600, 600, 600, 600, 250, 150, 50}, d[kArmDof] = {50, 50, 50, 50, 30, 25, 15};
  for (int a = 0; a < kNumArms; ++a)
    for (int j = 0; j < kArmDof; ++j) {
      l.hold_stiffness[a * kArmDof + j] = k[j];
      l.hold_damping[a * kArmDof + j] = d[j];
    }
  return l;
}

CommandGuard::CommandGuard(const GuardLimits& limits) : limits_(limits) {}

void CommandGuard::reset() {
  cmd_ = prev_cmd_ = Held();
  has_prev_ = false;
  fallback_ = true;
  holding_ = false;
  ff_.setZero();
  last_width_ = {kMaxFingerWidth, kMaxFingerWidth};
  last_force_ = {kMaxGripForce, kMaxGripForce};
}

Verdict CommandGuard::submit(const TorqueCommand& cmd, int64_t current_tick) {
  Verdict v = Verdict::kAccepted;
  if (cmd.num_joints != kDof || cmd.tau == nullptr) {
    v = Verdict::kWrongSize;
  } else {
    for (int i = 0; i < kDof && v == Verdict::kAccepted; ++i)
      if (!std::isfinite(cmd.tau[i])) v = Verdict::kNotFinite;
    for (int a = 0; a < kNumArms && v == Verdict::kAccepted; ++a) {
      if (!std::isfinite(cmd.finger_width[a]) || !std::isfinite(cmd.finger_force[a]))
        v = Verdict::kNotFinite;
      else if (cmd.finger_width[a] < 0 || cmd.finger_width[a] > kMaxFingerWidth + 1e-9 ||
               cmd.finger_force[a] < 0 || cmd.finger_force[a] > kMaxGripForce + 1e-9)
        v = Verdict::kOutOfRange;
    }
    if (v == Verdict::kAccepted && cmd.state_tick > current_tick) v = Verdict::kFromFuture;
  }
  if (v != Verdict::kAccepted) {
    ++rejected_;
    return v;
  }
  // An older command than the one held (reordered packets) is valid but not newer: keep ours.
  if (!cmd_.valid || cmd.state_tick >= cmd_.state_tick) {
    if (cmd_.valid && cmd.state_tick > cmd_.state_tick) prev_cmd_ = cmd_;
    cmd_.valid = true;
    cmd_.state_tick = cmd.state_tick;
    for (int i = 0; i < kDof; ++i) cmd_.tau[i] = cmd.tau[i];
    cmd_.width = cmd.finger_width;
    cmd_.force = cmd.finger_force;
  }
  return v;
}

SimInput CommandGuard::input(int64_t tick, const Vector14d& bias, const Vector14d& q, const Vector14d& qd) {
  SimInput in;
  // The command in effect: the newest one answering a state at least delay_ticks old.
  const int64_t newest = tick - limits_.delay_ticks;
  const Held* c = cmd_.valid && cmd_.state_tick <= newest         ? &cmd_
                  : prev_cmd_.valid && prev_cmd_.state_tick <= newest ? &prev_cmd_
                                                                      : nullptr;
  fallback_ = c == nullptr || tick - c->state_tick > limits_.stale_ticks;
  Vector14d want;
  if (fallback_) {
    if (!holding_) {  // the posture, and the load the commands carried, when they stopped
      q_hold_ = q;
      ff_hold_ = ff_;
    }
    holding_ = true;
    want = bias + ff_hold_ + limits_.hold_stiffness.cwiseProduct(q_hold_ - q) - limits_.hold_damping.cwiseProduct(qd);
  } else {
    holding_ = false;
    want = c->tau;
    last_width_ = c->width;
    last_force_ = c->force;
    ++applied_;
  }
  in.finger_width = last_width_;
  in.finger_force = last_force_;
  bool clamped = false;
  double step = limits_.tau_rate_max * limits_.dt;
  for (int i = 0; i < kDof; ++i) {
    double t = want[i];
    if (has_prev_) t = std::clamp(t, prev_tau_[i] - step, prev_tau_[i] + step);
    t = std::clamp(t, -limits_.tau_max[i], limits_.tau_max[i]);
    clamped |= t != want[i];
    in.tau[i] = t;
  }
  if (clamped && !fallback_) ++clamped_;
  // What the last applied command added to C qd + g: mostly the carried object's weight, which
  // the hold keeps feeding forward (an arm that dropped it would sag by load / stiffness).
  if (!fallback_) ff_ = in.tau - bias;
  prev_tau_ = in.tau;
  has_prev_ = true;
  return in;
}

}  // namespace davil
