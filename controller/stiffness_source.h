// StiffnessSource: where the controller's K comes from in an episode. FixedStiffness: one K for
// the whole run (IC and the fixed-K demo). UniformStiffness: the OIC baseline, each axis drawn
// uniformly from the policy's bins (multiples of `step` in [lo, hi]) once per episode.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "controller/control_law.h"

namespace davil {

using StiffnessPair = std::array<Vector6d, 2>;

class StiffnessSource {
 public:
  virtual ~StiffnessSource() = default;
  virtual void reset(uint64_t episode_seed) = 0;
  virtual StiffnessPair at(int64_t tick) = 0;
};

class FixedStiffness : public StiffnessSource {
 public:
  explicit FixedStiffness(const Vector6d& k) : k_{k, k} {}
  void reset(uint64_t) override {}
  StiffnessPair at(int64_t) override { return k_; }

 private:
  StiffnessPair k_;
};

class UniformStiffness : public StiffnessSource {
 public:
  UniformStiffness(const Vector6d& lo, const Vector6d& hi, double step = 20.0) : lo_(lo), hi_(hi), step_(step) {}
  void reset(uint64_t episode_seed) override;
  StiffnessPair at(int64_t) override { return k_; }

 private:
  Vector6d lo_, hi_;
  double step_;
  StiffnessPair k_{};
};

// The stiffness used when nothing else is said (controller config default, fixed-K demo).
Vector6d default_stiffness();
// "kx,ky,kz,kphi,ktheta,kpsi" -> K; throws std::invalid_argument naming the text unless it is
// six finite non-negative numbers.
Vector6d parse_stiffness(const std::string& text);
// The OIC range: each axis in multiples of 20 from 20 to K_max, K_max = 2 x the default.
UniformStiffness oic_stiffness();

}  // namespace davil
