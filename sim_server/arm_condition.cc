#include "sim_server/arm_condition.h"

#include <cmath>
#include <stdexcept>

namespace davil {

ArmCondition ArmCondition::by_name(const std::string& name) {
  ArmCondition c;
  c.name = name;
  if (name == "ideal") return c;
  if (name != "real") throw std::invalid_argument("unknown condition '" + name + "': valid conditions are ideal, real");
  c.joint_friction = true;
  // Encoder-level position noise at the arm's ~0.1 mm repeatability over ~1 m of reach.
  c.q_noise = 1e-4;
  // libfranka's dq is a finite difference at 1 kHz: 1e-5 rad of position jitter per sample
  // is 0.01 rad/s.
  c.qd_noise = 0.01;
  // Franka's external wrench estimate comes from its joint torque sensors: ~0.5 N / 0.05 Nm.
  c.force_noise = 0.5;
  c.torque_noise = 0.05;
  c.delay_ticks = 1;
  return c;
}

Vector7d gaz_friction(const Vector7d& qd) {
  static const double phi1[7] = {0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489};
  static const double phi2[7] = {5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336};
  static const double phi3[7] = {0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047, 0.0035526};
  Vector7d tau;
  for (int j = 0; j < 7; ++j)
    tau[j] = phi1[j] / (1.0 + std::exp(-phi2[j] * (qd[j] + phi3[j]))) - phi1[j] / (1.0 + std::exp(-phi2[j] * phi3[j]));
  return tau;
}

void MeasurementNoise::reset(uint64_t episode_seed) {
  rng_.seed(episode_seed ^ 0x5bd1e9955bd1e995ULL);
  normal_.reset();
}

void MeasurementNoise::apply(SimState* s) {
  if (c_.q_noise == 0 && c_.qd_noise == 0 && c_.force_noise == 0 && c_.torque_noise == 0) return;
  for (int i = 0; i < kDof; ++i) {
    s->q[i] += c_.q_noise * normal_(rng_);
    s->qd[i] += c_.qd_noise * normal_(rng_);
  }
  for (auto& w : s->wrench)
    for (int k = 0; k < 6; ++k) w[k] += (k < 3 ? c_.force_noise : c_.torque_noise) * normal_(rng_);
}

}  // namespace davil
