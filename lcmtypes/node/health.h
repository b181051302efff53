// HealthReporter: publishes a process's HEALTH message at 10 Hz (call tick() from its loop).
// A launcher waits for every process to report healthy before it starts an episode.
#pragma once
#include <davil/health_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <string>

#include "node/bus.h"

namespace davil {

class HealthReporter {
 public:
  HealthReporter(lcm::LCM& lcm, std::string process) : lcm_(lcm) { msg_.process = std::move(process); }
  void error(const std::string& message) { msg_.message = message; }
  void ok() { msg_.message.clear(); }
  health_t& msg() { return msg_; }  // loop statistics, filled in by the owner
  void tick(int64_t tick) {
    int64_t now = monotonic_us();
    if (now - last_ < 100000) return;
    last_ = now;
    msg_.utime = wall_us();
    msg_.tick = tick;
    msg_.status = msg_.message.empty() ? 1 : 2;
    lcm_.publish(channel::kHealth, &msg_);
  }

 private:
  lcm::LCM& lcm_;
  health_t msg_{};
  int64_t last_ = 0;
};

}  // namespace davil
