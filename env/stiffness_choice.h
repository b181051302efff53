// StiffnessChoice: which stiffness source an in-process episode runs with - one K (fixed), the
// OIC draw (uniform) or a learned policy (greedy) - chosen in one place for every tool
// (run_episodes, evaluate, the trainer's validation, render_episode). StiffnessSources holds a
// thread's sources and hands out the chosen one; the runner resets it per episode.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "policy/stiffness_source.h"
#include "env/policy_stiffness.h"

namespace davil {

struct StiffnessChoice {
  using Kind = StiffnessSourceKind;
  Kind kind = Kind::kFixed;
  Vector6d k = default_stiffness();  // kFixed
  const Policy* policy = nullptr;    // kPolicy; must outlive the sources

  static StiffnessChoice fixed(const Vector6d& k) { return {Kind::kFixed, k, nullptr}; }
  static StiffnessChoice uniform() { return {Kind::kUniform, default_stiffness(), nullptr}; }
  static StiffnessChoice learned(const Policy& p) { return {Kind::kPolicy, default_stiffness(), &p}; }
  // The --k-source flag, "fixed" or "uniform"; throws std::invalid_argument naming the valid ones.
  static Kind parse_kind(const std::string& name);
};

class StiffnessSources {
 public:
  StiffnessSource& get(const StiffnessChoice& c);
  // The policy source get() handed out last (its K trace), or null.
  PolicyStiffness* learned() { return learned_.get(); }

 private:
  std::optional<FixedStiffness> fixed_;
  UniformStiffness uniform_ = oic_stiffness();
  std::unique_ptr<PolicyStiffness> learned_;
  const Policy* learned_for_ = nullptr;
};

}  // namespace davil
