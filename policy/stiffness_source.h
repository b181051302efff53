// StiffnessSource: where the controller's K comes from in an episode. FixedStiffness: one K for
// the whole run (IC and the fixed-K demo). UniformStiffness: the OIC baseline, each axis drawn
// uniformly from the policy's bins (StiffnessBins) once per episode.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "robot/stiffness.h"
#include "robot/stiffness_bins.h"

namespace davil {

// Which source an episode's K comes from: one K (fixed), OIC's per-episode draw (uniform) or a
// learned policy. The one list the tools, the evaluation protocol and the policy_server name.
enum class StiffnessSourceKind { kFixed, kUniform, kPolicy };
// "fixed" | "uniform" | "policy"; throws std::invalid_argument naming the valid ones.
StiffnessSourceKind parse_stiffness_source(const std::string& name);

struct ArmStateView;
// Only named here: a source that reads the episode so far (the policy, the reward audit) gets it
// from the in-process runner (env/). Issue 30's second step makes this decide(state, plan).
class TaskController;

class StiffnessSource {
 public:
  virtual ~StiffnessSource() = default;
  virtual void reset(uint64_t episode_seed) = 0;
  virtual StiffnessPair at(int64_t tick) = 0;
  // K for state s, before the controller's tick for it (what the episode runner calls). A
  // source that looks at the state and the episode so far (the learned policy) overrides it.
  virtual StiffnessPair decide(const ArmStateView& s, const TaskController& controller);
};

class FixedStiffness : public StiffnessSource {
 public:
  explicit FixedStiffness(const Vector6d& k) : k_{k, k} {}
  void reset(uint64_t) override {}
  StiffnessPair at(int64_t) override { return k_; }

 private:
  StiffnessPair k_;
};

class UniformStiffness : public StiffnessSource {
 public:
  explicit UniformStiffness(const StiffnessBins& bins) : bins_(bins) {}
  void reset(uint64_t episode_seed) override;
  StiffnessPair at(int64_t) override { return k_; }

 private:
  StiffnessBins bins_;
  StiffnessPair k_{};
};

// The OIC baseline: each axis uniform over StiffnessBins::oic() (the first set).
UniformStiffness oic_stiffness();

}  // namespace davil
