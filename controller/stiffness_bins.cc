#include "controller/stiffness_bins.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace davil {

const StiffnessBins& StiffnessBins::policy() {
  static const StiffnessBins bins = [] {
    // 100 * 2^(i/2) and 20 * 2^(i/2), rounded to multiples of 20 (duplicates at the bottom of the
    // rotational table dropped).
    const std::vector<double> t{100, 140, 200, 280, 400, 560, 800, 1140, 1600, 2260, 3200, 4520, 6400, 9060, 12800, 18100, 25600};
    const std::vector<double> r{20, 40, 60, 80, 120, 160, 220, 320, 460, 640, 900, 1280, 1820, 2560};
    StiffnessBins b;
    for (int a = 0; a < 6; ++a) b.values[a] = a < 3 ? t : r;
    return b;
  }();
  return bins;
}

Vector6d StiffnessBins::at(const std::array<int, 6>& index) const {
  Vector6d k;
  for (int a = 0; a < 6; ++a) {
    if (index[a] < 0 || index[a] >= count(a))
      throw std::out_of_range("stiffness bin " + std::to_string(index[a]) + " on axis " + std::to_string(a) +
                              " is outside 0.." + std::to_string(count(a) - 1));
    k[a] = values[a][index[a]];
  }
  return k;
}

bool StiffnessBins::contains(const Vector6d& k) const {
  for (int a = 0; a < 6; ++a)
    if (std::find(values[a].begin(), values[a].end(), k[a]) == values[a].end()) return false;
  return true;
}

}  // namespace davil
