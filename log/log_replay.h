// Log-driven regression check of the controller: a recorded log's inputs to the controller
// (PLAN, STIFFNESS, ARM_STATE, in log order, bytes unchanged) are published on a private bus to a
// fresh controller process, and every torque it sends is compared with the logged command that
// answered the same state. A lockstep log replays bit for bit through an unchanged controller; a
// changed controller shows the first tick it differs at. A real-time log compares approximately
// (the live controller saw each STIFFNESS when it arrived, not in log order): its largest
// difference is the figure.
#pragma once
#include <lcm/lcm-cpp.hpp>

#include <string>

namespace davil {

struct ReplayReport {
  long long states = 0;           // ARM_STATE fed
  long long compared = 0;         // logged commands with an answer to compare against
  long long identical = 0;        // ... bit for bit, all 14 torques
  long long unanswered = 0;       // logged commands the fresh controller did not answer in time
  long long first_unanswered_tick = -1;
  long long state_missing = 0;
  long long repeated = 0;         // a second logged answer to the same state (not compared again)    // logged commands whose state the log does not hold (not comparable)
  long long first_diff_tick = -1; // state tick of the first differing torque
  int first_diff_joint = -1;
  double first_logged = 0, first_replayed = 0;
  double max_abs_diff = 0;        // Nm, over every compared command
  long long state_gaps = 0;       // ticks missing between consecutive logged states (logger loss)
  long long first_gap_tick = -1;  // the first state tick missing from the log
};

// Throws std::runtime_error naming the file when it cannot be read as an LCM log.
// answer_timeout_ms: how long to wait for the controller's answer to each logged command.
ReplayReport replay_check(const std::string& log_path, lcm::LCM& bus, int answer_timeout_ms = 1000);

// The period, in ticks, of the log's STIFFNESS decisions (the gcd of their state ticks within an
// episode): what the fresh controller's --await-stiffness must be for a lockstep policy run to
// replay exactly. 0 when the log holds fewer than two decisions.
long long stiffness_period(const std::string& log_path);

}  // namespace davil
