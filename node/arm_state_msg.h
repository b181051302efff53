// What a controller-side process sees of an ARM_STATE message: the same ArmStateView the
// in-process runner builds from the simulator (exact copies of every double, poses through
// Pose::from7), shared by the controller and the policy_server so both see one state.
#pragma once
#include <davil/arm_state_t.hpp>

#include <string>

#include "robot/arm_state.h"

namespace davil {

// True when every field the controller reads is finite and below 1e3 in magnitude (the wrench:
// kWrenchBound), the joint count is 14 and tick and episode are not negative. Allocation-free.
bool usable(const arm_state_t& s);
// Why a state is not usable, naming the field ("wrench[1][2] = ..."); "" when it is.
std::string unusable_why(const arm_state_t& s);
// N: a simulated wrist's force spikes past 1 kN when a dropped 5 kg object strikes (measured
// 1133 N); a message beyond this is corrupt, not a state.
constexpr double kWrenchBound = 1e5;
ArmStateView view_of(const arm_state_t& s);
// What a republished state repeats exactly and another publisher's state would not (FNV-1a over
// the joint state and the object pose): StateKey::values.
uint64_t state_hash(const arm_state_t& s);

}  // namespace davil
