#include "robot/stiffness_bins.h"

#include <cmath>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace davil {

namespace {
// 100 * 2^(i/2) and 20 * 2^(i/2), rounded to multiples of 20 (duplicates at the bottom of the
// rotational table dropped); the policy set ends at kMaxStiffness, 100000, and 10000.
const std::vector<double> kTrans{100, 140, 200, 280, 400, 560, 800, 1140, 1600, 2260, 3200, 4520, 6400, 9060, 12800, 18100, 25600};
const std::vector<double> kRot{20, 40, 60, 80, 120, 160, 220, 320, 460, 640, 900, 1280, 1820, 2560};
const std::vector<double> kTransMore{36200, 51200, 72400, 100000};
const std::vector<double> kRotMore{3620, 5120, 7240, 10000};

StiffnessBins make(bool more) {
  StiffnessBins b;
  for (int a = 0; a < 6; ++a) {
    b.values[a] = a < 3 ? kTrans : kRot;
    if (more) {
      const auto& extra = a < 3 ? kTransMore : kRotMore;
      b.values[a].insert(b.values[a].end(), extra.begin(), extra.end());
    }
  }
  return b;
}
}  // namespace

const StiffnessBins& StiffnessBins::first() {
  static const StiffnessBins bins = make(false);
  return bins;
}

const StiffnessBins& StiffnessBins::policy() {
  static const StiffnessBins bins = make(true);
  return bins;
}

bool StiffnessBins::known(const std::array<std::vector<double>, 6>& values) {
  return values == first().values || values == policy().values;
}

int StiffnessBins::prior_index(const std::vector<double>& axis_values, int axis, double center_k) {
  const double k = axis < 3 ? center_k : center_k / 5;
  auto it = std::find(axis_values.begin(), axis_values.end(), k);
  if (it == axis_values.end()) throw std::out_of_range("stiffness bins of axis " + std::to_string(axis) + " lack the prior's " + std::to_string(int(k)));
  return int(it - axis_values.begin());
}

int StiffnessBins::nearest(const std::vector<double>& axis_values, double k) {
  int best = 0;
  for (int i = 1; i < int(axis_values.size()); ++i)
    if (std::abs(std::log(axis_values[i] / k)) < std::abs(std::log(axis_values[best] / k))) best = i;
  return best;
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
