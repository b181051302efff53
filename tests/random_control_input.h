// A random but plausible controller input for the QP and control-law tests: joints inside their
// limits (less `margin` of each range), velocities up to `speed` x the limit, a tool reference a
// few cm and up to ~0.2 rad from the current tool pose with a random twist, and K on multiples
// of 20 up to 20 * k_steps on every axis.
#pragma once
#include <cmath>
#include <random>

#include "controller/control_law.h"

namespace davil {

inline ControlInput random_control_input(const DualArmModel& model, std::mt19937& rng, double speed = 0.5,
                                         double margin = 0.05, int k_steps = 300) {
  std::uniform_real_distribution<double> u01(0, 1), u(-1, 1);
  ControlInput in;
  for (int a = 0; a < 2; ++a) {
    const ArmLimits& l = model.arm(a).limits();
    for (int j = 0; j < 7; ++j) {
      in.q[7 * a + j] = l.q_min[j] + (margin + (1 - 2 * margin) * u01(rng)) * (l.q_max[j] - l.q_min[j]);
      in.qd[7 * a + j] = speed * l.qd_max[j] * u(rng);
    }
    in.finger_width[a] = 0.08 * u01(rng);
  }
  std::array<ArmDynamics, 2> dyn;
  model.compute(in.q, in.qd, in.finger_width, &dyn);
  for (int a = 0; a < 2; ++a) {
    Pose x = Pose::from(dyn[a].tool);
    in.ref.ee[a].pose.p = x.p + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), 1).normalized();
    in.ref.ee[a].pose.q = (x.q * Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * u(rng), axis))).normalized();
    for (int i = 0; i < 6; ++i) {
      in.ref.ee[a].twist[i] = 0.2 * u(rng);
      in.K[a][i] = 20 * std::floor(1 + k_steps * u01(rng));
    }
  }
  return in;
}

}  // namespace davil
