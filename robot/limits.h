// The Franka Panda's and Franka Hand's limits that several processes enforce or assume, in one
// place (datasheet figures, DESIGN.md §2). The simulated driver (sim_server's CommandGuard)
// enforces them; the controller and the plan stay inside them. Joint position and velocity
// limits live with the kinematics in models/panda.urdf (written by tools/gen_models.py), where
// both KDL (the controller) and MuJoCo (the sim) read them.
#pragma once
#include <array>
#include <cstdint>

namespace davil {

constexpr int kNumArms = 2;  // 0 = left, 1 = right
constexpr int kArmDof = 7;
constexpr int kDof = kNumArms * kArmDof;

constexpr double kMaxFingerWidth = 0.08;  // m, the hand fully open
constexpr double kMaxGripForce = 70.0;    // N per finger, the hand's continuous force
// Nm, joint torque: joints 1-4 and 5-7 (the model's actuators carry the same figures).
constexpr std::array<double, 7> kJointTorqueMax{87, 87, 87, 87, 12, 12, 12};
constexpr double kTorqueRateMax = 1000.0;  // Nm/s, the commanded torque's rate
constexpr double kTickSeconds = 0.001;     // the 1 kHz control exchange
constexpr double kGravity = 9.81;          // m/s^2, down -z: models/dual_panda.xml's gravity
// The driver stops taking a command this many ticks old (libfranka: 20 lost 1 ms packets) and
// holds the arms: the controller then treats the missed ticks as an outage.
constexpr int64_t kStaleTicks = 20;

}  // namespace davil
