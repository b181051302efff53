// ControllerNode: the controller's LCM face. Answers every ARM_STATE with a TORQUE_CMD for the
// same tick (so it works unchanged against a lockstep or a real-time sim_server) and reports
// HEALTH. Mode "hold": gravity compensation from the robot model, tau = C qd + g, which keeps
// both arms where they are; it prints the joint drift when it stops.
#pragma once
#include <atomic>
#include <string>

namespace davil {

struct ControllerNodeOptions {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string mode = "hold";
  double duration_s = 0;       // stop after this much simulated time (0: until signalled)
  int64_t state_timeout_ms = 0;  // exit with an error if no state arrives for this long (0: wait)
};

// Returns the process exit code.
int run_controller_node(const ControllerNodeOptions& options, const std::atomic<bool>& stop);

}  // namespace davil
