// ArmCondition: what a Franka in a lab adds to a perfect simulator, as one named choice shared by
// sim_server and the in-process runner (so a real-time run over LCM gets the same physics):
//  - ideal (the paper's simulation): nothing added;
//  - real: joint friction in the simulated arm (Gaz et al. 2019's identified sigmoid model) that
//    the controller's model does not have, Gaussian noise on the reported joint positions,
//    velocities and wrist wrenches, and one control tick of actuation delay (the command that
//    answers state t acts from t + 1 on, as libfranka's 1 ms exchange does).
// The carried object's mass is unknown to the controller in both conditions (its model holds the
// arms only). Noise is drawn from a generator seeded per episode, so runs stay deterministic.
#pragma once
#include <cstdint>
#include <random>
#include <string>

#include "sim_server/scene.h"

namespace davil {

struct ArmCondition {
  std::string name = "ideal";
  bool joint_friction = false;
  double q_noise = 0.0;       // rad, standard deviation
  double qd_noise = 0.0;      // rad/s
  double force_noise = 0.0;   // N, wrist force
  double torque_noise = 0.0;  // Nm, wrist torque
  int delay_ticks = 0;        // ticks between the state a command answers and its first tick of effect

  // "ideal" or "real"; throws std::invalid_argument naming the valid conditions.
  static ArmCondition by_name(const std::string& name);
};

// Gaz et al. 2019 friction torque of the seven Panda joints at velocity qd, N·m: the torque a
// motor spends on friction (it opposes motion; zero at rest by construction of the model).
Vector7d gaz_friction(const Vector7d& qd);

// Measurement noise of the reported state: seeded per episode, one draw per published tick.
class MeasurementNoise {
 public:
  explicit MeasurementNoise(const ArmCondition& condition = {}) : c_(condition) {}
  void reset(uint64_t episode_seed);
  // Adds noise to q, qd and the wrenches of `s` in place (nothing in the ideal condition).
  void apply(SimState* s);

 private:
  ArmCondition c_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace davil
