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
  if (rule.window > 0) {
    const int w = rule.window;
    if (n < 2 * w) return false;
    auto mean = [&](int from) {
      double s = 0;
      for (int i = from; i < from + w; ++i) s += ok[size_t(i)];
      return s / w;
    };
    double before = INFINITY;
    for (int from = 0; from + w <= n - w; ++from) before = std::min(before, mean(from));
    return mean(n - w) > (1 - rule.fraction) * before;
  }
  const int last = (n + 3) / 4;
  const double before = *std::min_element(ok.begin(), ok.end() - last);
  const double recent = *std::min_element(ok.end() - last, ok.end());
  return recent > (1 - rule.fraction) * before;
}

int exported_index(const std::vector<double>& v, double fraction) {
  double best = INFINITY;
  for (double x : v)
    if (std::isfinite(x)) best = std::min(best, x);
  int pick = -1;
  for (int i = 0; i < int(v.size()); ++i)
    if (std::isfinite(v[size_t(i)]) && v[size_t(i)] <= (1 + fraction) * best) pick = i;
  return pick;
}

}  // namespace davil
