// SimNode: sim_server's LCM face, a thin adapter around SimCore (sim_core.h: the Scene behind
// its CommandGuard, and the condition). Publishes ARM_STATE every tick, submits TORQUE_CMD to
// the core, starts an episode on TASK_REQUEST and reports HEALTH at 10 Hz.
//  - lockstep: steps only when an accepted command answering the last state arrives; while
//    waiting it republishes the state every 50 ms (late joiners, lost packets) and gives up
//    with an error after `timeout_ms`.
//  - real-time: 1 kHz on absolute deadlines, counting late ticks; the guard falls back to
//    gravity compensation + damping when commands go stale.
#pragma once
#include <atomic>
#include <memory>
#include <string>

#include "node/lcm_node.h"
#include "sim_server/sim_core.h"

namespace davil {

struct SimNodeOptions {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  SceneConfig scene;
  ArmCondition condition;  // ideal | real: friction, state noise, one tick of actuation delay
  bool lockstep = false;
  int64_t timeout_ms = 10000;  // lockstep: longest wait for a command
  int64_t stale_ms = 20;       // real-time: command age that triggers the fallback
  double duration_s = 0;       // stop after this much simulated time; 0 = until signalled
  int64_t run_id = 0;          // the group's run id (node/run_id.h); 0: a random one, printed at start
  // A second bus for the 1 kHz traffic (ARM_STATE, TORQUE_CMD), heard only by the sim and the
  // controller; the main bus then gets every 10th state. Empty: everything on lcm_url.
  std::string fast_url;
};

// Runs until `stop` is set, the duration is reached, or a lockstep timeout. Returns the
// process exit code (0 clean, 3 lockstep timeout) and prints errors to stderr.
int run_sim_node(const SimNodeOptions& options, const std::atomic<bool>& stop);
// The same node, for driving its handlers directly (LcmNode::deliver).
std::unique_ptr<LcmNode> make_sim_node(const SimNodeOptions& options);

}  // namespace davil
