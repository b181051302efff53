#include "env/stiffness_choice.h"

#include <stdexcept>

namespace davil {

StiffnessChoice::Kind StiffnessChoice::parse_kind(const std::string& name) {
  // A policy is chosen by its file (--policy), not by this name.
  if (name == "fixed" || name == "uniform") return parse_stiffness_source(name);
  throw std::invalid_argument("--k-source must be fixed or uniform, not '" + name + "'");
}

StiffnessSource& StiffnessSources::get(const StiffnessChoice& c) {
  switch (c.kind) {
    case StiffnessChoice::Kind::kFixed:
      fixed_.emplace(c.k);
      return *fixed_;
    case StiffnessChoice::Kind::kUniform:
      return uniform_;
    case StiffnessChoice::Kind::kPolicy:
      if (!c.policy) throw std::invalid_argument("a policy stiffness source needs a policy");
      if (!learned_ || learned_for_ != c.policy) {
        learned_ = std::make_unique<PolicyStiffness>(*c.policy, true);
        learned_for_ = c.policy;
      }
      return *learned_;
  }
  throw std::logic_error("unknown stiffness choice");
}

}  // namespace davil
