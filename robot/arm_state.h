// ArmStateView: what the driver reports of both arms at one tick, as every consumer reads it
// (the control laws, the policy's observation, the episode's metrics), whichever transport it
// came by: an ARM_STATE message (node/arm_state_msg.h) or the in-process simulator.
#pragma once
#include <array>
#include <cstdint>

#include "robot/pose.h"
#include "robot/types.h"

namespace davil {

struct ArmStateView {
  int64_t tick = 0;
  Vector14d q = Vector14d::Zero(), qd = Vector14d::Zero();
  std::array<double, 2> finger_width{};
  Pose object;                      // true object pose (metrics only; the laws never read it)
  std::array<Pose, 2> tool;         // tool poses as the driver reports them
  std::array<Vector6d, 2> wrench{};  // wrist F/T per hand, hand frame, force first
};

}  // namespace davil
