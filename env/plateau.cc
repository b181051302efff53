#include "env/plateau.h"

#include <algorithm>
#include <cmath>

namespace davil {

bool plateaued(const std::vector<double>& v, const PlateauRule& rule) {
  std::vector<double> ok;
  for (double x : v)
    if (std::isfinite(x)) ok.push_back(x);
  const int n = int(ok.size());
  if (n < std::max(rule.min_points, 2)) return false;
  const int last = (n + 3) / 4;
  const double before = *std::min_element(ok.begin(), ok.end() - last);
  const double recent = *std::min_element(ok.end() - last, ok.end());
  return recent > (1 - rule.fraction) * before;
}

}  // namespace davil
