// CommandGuard: the driver-side safety layer between received torque commands and the physics,
// modelled on real arm drivers (libfranka, Drake's iiwa driver). It
//  - rejects and counts commands with NaN/Inf, a wrong joint count, finger fields out of
//    range, or a state tick from the future: they are never applied;
//  - clamps torques to the joint torque limits and to the torque rate limit (1000 Nm/s);
//  - falls back to holding the joint positions it had when the commands stopped - gravity
//    compensation, the load the last command carried, and a joint PD (libfranka's joint
//    impedance example gains), like a robot braking in place - when the newest accepted command answers a state more than
//    `stale_ticks` old (or no command has arrived yet); fresh commands take over again through
//    the same torque-rate limit, so leaving the hold is smooth;
//  - with `delay_ticks` = 1 (the real condition) applies at tick t the newest command that
//    answers a state no later than t - 1: one tick of actuation delay, as on a real arm.
// sim_server's process and the in-process runner both put it in front of Scene, so the two
// apply bit-identical torques.
#pragma once
#include <array>
#include <cstdint>

#include "sim_server/scene.h"

namespace davil {

struct TorqueCommand {
  int64_t state_tick = 0;      // tick of the state this command answers
  int num_joints = 0;
  const double* tau = nullptr;  // num_joints values, Nm
  std::array<double, 2> finger_width{};
  std::array<double, 2> finger_force{};
};

enum class Verdict { kAccepted, kWrongSize, kNotFinite, kOutOfRange, kFromFuture };
const char* to_string(Verdict v);

inline Vector14d default_tau_max() {
  Vector14d t;
  for (int i = 0; i < kDof; ++i) t[i] = kJointTorqueMax[size_t(i % kArmDof)];
  return t;
}

struct GuardLimits {
  Vector14d tau_max = default_tau_max();         // Nm, per joint (Scene: from the model's actuators)
  double tau_rate_max = kTorqueRateMax;         // Nm/s
  double dt = kTickSeconds;                     // s per tick
  int64_t stale_ticks = kStaleTicks;            // the driver's fallback beyond this command age
  Vector14d hold_stiffness = Vector14d::Zero();    // Nm/rad, fallback PD about the held posture
  Vector14d hold_damping = Vector14d::Zero();      // Nm s/rad
  int delay_ticks = 0;                           // 0 or 1
  static GuardLimits for_scene(const Scene& scene);
};

class CommandGuard {
 public:
  explicit CommandGuard(const GuardLimits& limits);

  // Validates and stores the command; `current_tick` is the newest state tick published.
  Verdict submit(const TorqueCommand& cmd, int64_t current_tick);
  // The input to apply at `tick`: the last accepted command or the fallback, then clamped.
  // `bias` is C qd + g at the current state, `q` and `qd` the joint positions and velocities.
  SimInput input(int64_t tick, const Vector14d& bias, const Vector14d& q, const Vector14d& qd);
  // Forget the last command and the torque history (episode reset).
  void reset();

  bool fallback() const { return fallback_; }
  const Vector14d& held_posture() const { return q_hold_; }  // valid while in fallback
  int64_t applied() const { return applied_; }
  int64_t rejected() const { return rejected_; }
  int64_t clamped() const { return clamped_; }
  const GuardLimits& limits() const { return limits_; }

 private:
  GuardLimits limits_;
  struct Held {
    bool valid = false;
    int64_t state_tick = 0;
    Vector14d tau = Vector14d::Zero();
    std::array<double, 2> width{kMaxFingerWidth, kMaxFingerWidth};
    std::array<double, 2> force{kMaxGripForce, kMaxGripForce};
  };
  // The newest accepted command and the one before it (what a one-tick delay still applies).
  Held cmd_, prev_cmd_;
  std::array<double, 2> last_width_{kMaxFingerWidth, kMaxFingerWidth};
  std::array<double, 2> last_force_{kMaxGripForce, kMaxGripForce};
  bool has_prev_ = false;
  Vector14d prev_tau_ = Vector14d::Zero();
  bool fallback_ = true, holding_ = false;
  Vector14d q_hold_ = Vector14d::Zero(), ff_ = Vector14d::Zero(), ff_hold_ = Vector14d::Zero();
  int64_t applied_ = 0, rejected_ = 0, clamped_ = 0;
};

}  // namespace davil
