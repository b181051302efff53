// StiffnessBins: the discrete stiffness values the policy acts in (the paper: K in bins of
// multiples of 20), one table per axis - kx ky kz in N/m, k_phi k_theta k_psi in Nm/rad, in steps
// of about sqrt(2). Two sets, each policy file naming its own:
//  - first (the 28 policies trained before the landscape went past 25600): 100 ... 25600 N/m,
//    20 ... 2560 Nm/rad, from where a 5 kg object sags out of tolerance or drops to past the
//    laptop's and the stockpot's edge. OIC draws uniformly from these (the baseline stays as it
//    was measured: its extra draws past every real edge would only be drops).
//  - policy (new training): the same, continued to 100000 N/m (kMaxStiffness) and 10000 Nm/rad:
//    one step past every object's edge in the real condition (<= 25600) and up to the ideal
//    condition's optimum for the chair, crate and stool (no edge below 100000; README).
#pragma once
#include <array>
#include <vector>

#include "robot/types.h"

namespace davil {

struct StiffnessBins {
  std::array<std::vector<double>, 6> values;  // per axis, ascending

  // The extended set (a training config's stiffness_bins = extended): translational 100 ...
  // 100000 N/m (21 values), rotational 20 ... 10000 Nm/rad (18 values).
  static const StiffnessBins& policy();
  // The first set: 100 ... 25600 N/m (17 values), 20 ... 2560 Nm/rad (14 values).
  static const StiffnessBins& first();
  // OIC's draw (first()).
  static const StiffnessBins& oic() { return first(); }
  // Every set a policy file may hold (first, policy).
  static bool known(const std::array<std::vector<double>, 6>& values);
  // The bin of each axis the first policy prefers and the first decision's previous K stand on:
  // center_k N/m translational and center_k / 5 Nm/rad rotational. 1600 (the middle of the first
  // set) unless a training config names init_bin_center. Throws naming the axis if it is no bin.
  static int prior_index(const std::vector<double>& axis_values, int axis, double center_k = 1600);
  // The index of the bin of axis_values nearest to k in ln K (a K a policy held, or the
  // controller reports, snapped to a policy's bins).
  static int nearest(const std::vector<double>& axis_values, double k);
  int count(int axis) const { return int(values[axis].size()); }
  // K for one bin index per axis; throws std::out_of_range naming the axis for a bad index.
  Vector6d at(const std::array<int, 6>& index) const;
  // True if every value of k is one of its axis' bins.
  bool contains(const Vector6d& k) const;
};

}  // namespace davil
