#include "robot/stiffness.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace davil {

Vector6d default_stiffness() { return (Vector6d() << 1500, 1500, 1500, 150, 150, 150).finished(); }

std::optional<std::string> stiffness_fault(const Vector6d& k) {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(k[i]) || k[i] < 0 || k[i] > kMaxStiffness) {
      char b[120];
      std::snprintf(b, sizeof b, "axis %d is %g, outside [0, %g]", i, k[i], kMaxStiffness);
      return std::string(b);
    }
  return std::nullopt;
}

Vector6d parse_stiffness(const std::string& text) {
  Vector6d k;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &k[0], &k[1], &k[2], &k[3], &k[4], &k[5], &extra) != 6 ||
      stiffness_fault(k))
    throw std::invalid_argument("stiffness '" + text + "' is not six numbers kx,ky,kz,kphi,ktheta,kpsi in 0.." +
                                std::to_string(int(kMaxStiffness)));
  return k;
}

}  // namespace davil
