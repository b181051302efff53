#include "controller/stiffness_tank.h"

#include <algorithm>
#include <stdexcept>

namespace davil {

void StiffnessTank::reset() {
  started_ = false;
  energy_ = cfg_.initial_j;
  injected_ = filled_ = 0;
  held_ticks_ = 0;
}

Vector6d StiffnessTank::admit(const Vector6d& asked, const Vector6d& e) {
  if (!cfg_.enabled || !started_) {
    k_ = asked;
    started_ = true;
    return k_;
  }
  const Vector6d raise = (asked - k_).cwiseMax(0.0), lower = (k_ - asked).cwiseMax(0.0);
  // Lowering takes 1/2 dK e^2 out of the spring: it goes to the tank (up to its cap).
  const double returned = 0.5 * lower.dot(e.cwiseAbs2());
  energy_ = std::min(energy_ + returned, cfg_.max_j);
  injected_ -= returned;
  const double cost = 0.5 * raise.dot(e.cwiseAbs2());
  double share = 1.0;
  if (cost > energy_) {
    share = energy_ / cost;
    ++held_ticks_;
  }
  const double paid = share * cost;
  energy_ -= paid;
  injected_ += paid;
  k_ = asked.cwiseMin(k_) + share * raise;  // lowered at once, raised by the share paid for
  return k_;
}

void StiffnessTank::fill(const Vector6d& ed, const Matrix6d& D, double dt) {
  if (!cfg_.enabled) return;
  const double dissipated = std::max(ed.dot(D * ed), 0.0) * dt;
  filled_ += cfg_.fill_share * dissipated;
  energy_ = std::min(energy_ + cfg_.fill_share * dissipated, cfg_.max_j);
}

}  // namespace davil
