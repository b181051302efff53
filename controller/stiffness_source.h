// StiffnessSource: where the controller's K comes from in an episode. FixedStiffness: one K for
// the whole run (IC and the fixed-K demo). UniformStiffness: the OIC baseline, each axis drawn
// uniformly from the policy's bins (StiffnessBins) once per episode.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "controller/control_law.h"
#include "controller/stiffness_bins.h"

namespace davil {

using StiffnessPair = std::array<Vector6d, 2>;
struct ArmStateView;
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

// The stiffness used when nothing else is said (controller config default, fixed-K demo).
Vector6d default_stiffness();
// The largest stiffness any source may ask for (N/m and Nm/rad alike): the top of the policy's
// extended translational bins (stiffness_bins.h), and a sanity bound on anything else.
constexpr double kMaxStiffness = 1e5;
// The one range check of a stiffness, wherever it enters (a --k flag, a STIFFNESS message, the
// in-process sources): why k is not six finite numbers in [0, kMaxStiffness] ("axis 2 is nan,
// outside [0, 100000]"), or nothing when it is.
std::optional<std::string> stiffness_fault(const Vector6d& k);
// "kx,ky,kz,kphi,ktheta,kpsi" -> K; throws std::invalid_argument naming the text unless it is
// six numbers that pass stiffness_fault.
Vector6d parse_stiffness(const std::string& text);
// The OIC baseline: each axis uniform over the policy's bins (StiffnessBins::policy()).
UniformStiffness oic_stiffness();

}  // namespace davil
