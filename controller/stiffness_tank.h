// StiffnessTank: passive stiffness changes, whatever the K stream (Ferraguti, Secchi, Fantuzzi
// 2013, "A tank-based approach to impedance control with variable stiffness").
//
// Why: raising K while the hand is off its reference by e stores 1/2 dK e^2 in the impedance's
// spring at once (10^3 -> 10^5 N/m at 1 cm: 5 J), energy that no motion paid for. A stream that
// raises K and lowers it again, tick after tick, pumps energy in without bound - a policy's
// exploration, OIC's draws or a hostile STIFFNESS stream alike. So each arm keeps a tank:
//  - it starts an episode at initial_j, and the impedance dampers fill it with a share of what
//    they dissipate (fill_share of ed' D ed per tick), up to max_j;
//  - lowering K is always allowed: the 1/2 dK e^2 it takes out of the spring goes to the tank
//    (up to max_j), so K moving down and up again at the same error costs nothing;
//  - a raise costs 1/2 sum_i max(dK_i, 0) e_i^2, paid from the tank. When the tank cannot pay
//    for all of the raise, every raised axis goes the same fraction of the way; an empty tank holds
//    K where it is until the dampers refill it.
// So the net energy K changes put into an arm over an episode (raises paid minus lowerings
// returned) is at most initial_j plus fill_share of its dampers' dissipation. A policy whose K moves while the errors are small pays almost nothing:
// the tank binds only on raises at large errors (docs/controller.md, "Passive stiffness").
#pragma once
#include <cstdint>
#include <string>

#include "controller/control_law.h"

namespace davil {

struct StiffnessTankConfig {
  bool enabled = true;
  double initial_j = 2.0;   // J per arm at the start of an episode
  double max_j = 5.0;       // J: the most a tank holds (a bound on what one burst of raises gets)
  double fill_share = 0.5;  // share of the dampers' dissipation returned to the tank
};

class StiffnessTank {
 public:
  explicit StiffnessTank(const StiffnessTankConfig& config = {}) : cfg_(config) { reset(); }
  // A new episode: full initial budget, no K yet (the first K is set, not changed: it is free).
  void reset();
  // The K the impedance uses this tick, given the K asked for and the pose error e of the last
  // tick (m, rad). Every component of asked must be finite and >= 0 (checked where K enters).
  Vector6d admit(const Vector6d& asked, const Vector6d& e);
  // After the tick: the dampers' dissipation ed' D ed over dt refills the tank.
  void fill(const Vector6d& ed, const Matrix6d& D, double dt);

  double energy() const { return energy_; }      // J in the tank now
  // Net J that K changes put into the springs since reset: raises paid minus lowerings returned.
  double injected() const { return injected_; }
  double filled() const { return filled_; }      // J the dampers returned to it since reset
  int64_t held_ticks() const { return held_ticks_; }  // ticks on which a raise was cut short
  const Vector6d& k() const { return k_; }       // the K last admitted

 private:
  StiffnessTankConfig cfg_;
  Vector6d k_ = Vector6d::Zero();
  bool started_ = false;
  double energy_ = 0, injected_ = 0, filled_ = 0;
  int64_t held_ticks_ = 0;
};

}  // namespace davil
