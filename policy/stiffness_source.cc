#include "policy/stiffness_source.h"

#include <random>
#include <stdexcept>

#include "robot/arm_state.h"

namespace davil {

StiffnessSourceKind parse_stiffness_source(const std::string& name) {
  if (name == "fixed") return StiffnessSourceKind::kFixed;
  if (name == "uniform") return StiffnessSourceKind::kUniform;
  if (name == "policy") return StiffnessSourceKind::kPolicy;
  throw std::invalid_argument("unknown stiffness source '" + name + "': valid sources are fixed, uniform, policy");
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
