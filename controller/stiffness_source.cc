#include "controller/stiffness_source.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <random>

namespace davil {

Vector6d default_stiffness() { return (Vector6d() << 1500, 1500, 1500, 150, 150, 150).finished(); }

Vector6d parse_stiffness(const std::string& text) {
  Vector6d k;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &k[0], &k[1], &k[2], &k[3], &k[4], &k[5], &extra) != 6 ||
      !k.allFinite() || (k.array() < 0).any())
    throw std::invalid_argument("stiffness '" + text + "' is not six non-negative numbers kx,ky,kz,kphi,ktheta,kpsi");
  return k;
}

UniformStiffness oic_stiffness() {
  return UniformStiffness(Vector6d::Constant(20.0), 2.0 * default_stiffness(), 20.0);
}

void UniformStiffness::reset(uint64_t episode_seed) {
  std::mt19937_64 rng(episode_seed ^ 0x5851f42d4c957f2dULL);
  Vector6d k;
  for (int i = 0; i < 6; ++i) {
    int bins = int(std::floor((hi_[i] - lo_[i]) / step_ + 1e-9)) + 1;
    int b = std::uniform_int_distribution<int>(0, bins - 1)(rng);
    k[i] = lo_[i] + step_ * b;
  }
  k_ = {k, k};
}

}  // namespace davil
