#include "controller/stiffness_source.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <random>

#include "controller/task_controller.h"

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

StiffnessPair StiffnessSource::decide(const ArmStateView& s, const TaskController&) { return at(s.tick); }

UniformStiffness oic_stiffness() { return UniformStiffness(StiffnessBins::oic()); }

void UniformStiffness::reset(uint64_t episode_seed) {
  std::mt19937_64 rng(episode_seed ^ 0x5851f42d4c957f2dULL);
  std::array<int, 6> index;
  for (int i = 0; i < 6; ++i) index[i] = std::uniform_int_distribution<int>(0, bins_.count(i) - 1)(rng);
  Vector6d k = bins_.at(index);
  k_ = {k, k};
}

}  // namespace davil
