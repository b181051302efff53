// What a controller-side process sees of an ARM_STATE message: the same ArmStateView the
// in-process runner builds from the simulator (exact copies of every double, poses through
// Pose::from7), shared by the controller and the policy_server so both see one state.
#pragma once
#include <davil/arm_state_t.hpp>

#include "controller/task_controller.h"

namespace davil {

// True when every field the controller reads is finite and below 1e3 in magnitude, the joint
// count is 14 and tick and episode are not negative.
bool usable(const arm_state_t& s);
ArmStateView view_of(const arm_state_t& s);
// What a republished state repeats exactly and another publisher's state would not (FNV-1a over
// the joint state and the object pose): StateKey::values.
uint64_t state_hash(const arm_state_t& s);

}  // namespace davil
