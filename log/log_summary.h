// What an lcm-logger file holds, per channel (like `rosbag info`): message count, time span and,
// for the channels that carry a tick (ARM_STATE's tick; TORQUE_CMD's and the CONTROLLER_STATUS
// channels' state_tick), the first and last tick and the smallest and largest step between
// consecutive ones of one episode (ARM_STATE and the statuses carry it; TORQUE_CMD does not, so
// its steps span the log). That is how a user sees which bus got which rate: with the sim's
// --fast-url the main bus's ARM_STATE steps by 10, the fast bus's by 1.
#pragma once
#include <cstdint>
#include <map>
#include <string>

namespace davil {

struct ChannelSummary {
  long long messages = 0, undecodable = 0;
  int64_t first_us = 0, last_us = 0;  // log timestamps
  bool has_ticks = false;
  int64_t first_tick = 0, last_tick = 0, min_step = 0, max_step = 0;
  long long episodes = 0;  // distinct consecutive episode numbers seen (1 for TORQUE_CMD)
  int64_t last_episode = 0;
};

struct LogSummary {
  std::map<std::string, ChannelSummary> channels;
  long long events = 0;
};

// Throws std::runtime_error naming the file when it cannot be opened as an LCM log, or when it
// is not empty but holds no event (not an lcm-logger file).
LogSummary summarise_log(const std::string& path);
std::string to_text(const LogSummary& s);

}  // namespace davil
