// ControllerNode: the controller process's LCM face, an adapter around ControllerCore
// (controller_core.h: the plans, the K in force, the law or the hold). Answers every ARM_STATE
// with a TORQUE_CMD for the same tick (so it runs unchanged against a lockstep or a real-time
// sim_server) and a CONTROLLER_STATUS; reports HEALTH. Modes (ControlMode):
//   qp   - the QP variable impedance controller (TaskController) following the episode's PLAN
//   ic   - the classical impedance baseline, same plan
//   ic-osc - impedance with the QP's operational-space damping and no QP, same plan
//   hold - gravity compensation at the current posture (tau = C qd + g); prints the drift.
// It only commands when a state arrives: no state, no command (the driver then goes stale and
// falls back). Until the plan of a new episode arrives it does not answer that episode's states.
// K comes from STIFFNESS (per arm); before the first one the default; a stale K is kept.
#pragma once
#include <atomic>
#include <memory>
#include <string>

#include "controller/control_mode.h"
#include "controller/qp_controller.h"
#include "robot/stiffness.h"
#include "controller/task_controller.h"
#include "node/lcm_node.h"

namespace davil {

struct ControllerNodeOptions {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  ControlMode mode = ControlMode::kQp;
  std::string solver = "dual";
  JointLimitRows limit_rows = JointLimitRows::kBraking;  // qp mode: the QP's joint limit rows
  TaskSpace task_space = TaskSpace::kCooperative;      // qp mode: the impedance task while held
  bool stiffness_tank = true;                          // K changes paid from an energy tank
  PostureReference posture = PostureReference::kPlan;  // posture reference: grasp_posture.h
  bool load_feedforward = true;                        // the held weight fed forward: task_controller.h
  int loop_delay_ticks = 0;                            // the driver's command delay (bandwidth auto)
  double bandwidth_max = kBandwidthAuto;               // qp mode: the bandwidth cap (task_controller.h)
  Vector6d default_k = default_stiffness();
  double duration_s = 0;         // hold mode: stop after this much simulated time (0: until signalled)
  int64_t state_timeout_ms = 0;  // exit with an error if no state arrives for this long (0: wait)
  // Lockstep with a policy: at every N-th tick (the policy's period) wait for the STIFFNESS
  // decided from that state before answering it, as the in-process runner does (0: never wait).
  int64_t await_stiffness = 0;
  int64_t run_id = 0;  // the group's run id (node/run_id.h); 0: the first run heard (the sim it serves)
  // The sim's --fast-url: ARM_STATE in, TORQUE_CMD and the full-rate CONTROLLER_STATUS out on
  // it; PLAN, STIFFNESS, the 10 Hz status and HEALTH stay on lcm_url. Empty: all on lcm_url.
  std::string fast_url;
};

// Returns the process exit code.
int run_controller_node(const ControllerNodeOptions& options, const std::atomic<bool>& stop);
// The same node, for driving its handlers directly (LcmNode::deliver).
std::unique_ptr<LcmNode> make_controller_node(const ControllerNodeOptions& options);

}  // namespace davil
