// StiffnessBins: the discrete stiffness values the policy acts in (the paper: K in bins of
// multiples of 20), one table per axis - kx ky kz in N/m, k_phi k_theta k_psi in Nm/rad. The
// policy's range, chosen from the stiffness landscape (tools/landscape.sh, README): it spans
// from where a 5 kg object sags out of tolerance or is dropped (100-200 N/m) to past the edge
// where the QP turns infeasible and the internal force explodes (12800-25600 N/m for the laptop
// and the stockpot, in both conditions), in steps of about sqrt(2), every value a multiple of 20.
// OIC draws uniformly from the same bins.
#pragma once
#include <array>
#include <vector>

#include "controller/control_law.h"

namespace davil {

struct StiffnessBins {
  std::array<std::vector<double>, 6> values;  // per axis, ascending

  // The policy's bins: translational 100 ... 25600 N/m (17 values), rotational 20 ... 2560
  // Nm/rad (14 values).
  static const StiffnessBins& policy();
  int count(int axis) const { return int(values[axis].size()); }
  // K for one bin index per axis; throws std::out_of_range naming the axis for a bad index.
  Vector6d at(const std::array<int, 6>& index) const;
  // True if every value of k is one of its axis' bins.
  bool contains(const Vector6d& k) const;
};

}  // namespace davil
