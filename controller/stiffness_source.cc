#include "controller/stiffness_source.h"

#include <cmath>
#include <random>

namespace davil {

Vector6d default_stiffness() { return (Vector6d() << 1500, 1500, 1500, 150, 150, 150).finished(); }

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
