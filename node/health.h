// HealthReporter: publishes a process's HEALTH message at 10 Hz (call tick() from its loop).
// A launcher waits for every process to report healthy before it starts an episode.
// error(): the process cannot do its job as asked (status 2). warn(): it rejected an input and
// goes on (a malformed task or plan, an implausible state): status stays healthy, the message
// names the last rejection - so hostile traffic cannot make a working group look broken.
#pragma once
#include <davil/health_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <string>

#include "node/bus.h"

namespace davil {

class HealthReporter {
 public:
  HealthReporter(lcm::LCM& lcm, std::string process) : lcm_(lcm) { msg_.process = std::move(process); }
  void error(const std::string& message) { error_ = message; }
  void warn(const std::string& message) { warning_ = message; }
  void ok() { error_.clear(), warning_.clear(); }
  health_t& msg() { return msg_; }  // loop statistics, filled in by the owner
  // The process's subscriptions: their undecodable and failed-handler counts go on every report,
  // and a handler's failure is named until something newer is.
  void watch(const Subscriptions* subs) { subs_ = subs; }
  // True when the next tick() publishes: fill in (and then restart) the loop statistics only
  // then, off the 1 kHz path (percentiles sort a copy).
  bool due() const { return monotonic_us() - last_ >= 100000; }
  void tick(int64_t tick) {
    int64_t now = monotonic_us();
    if (now - last_ < 100000) return;
    last_ = now;
    msg_.utime = wall_us();
    msg_.tick = tick;
    if (subs_) {
      msg_.undecodable_messages = subs_->undecodable();
      if (subs_->handler_errors() > msg_.handler_errors) warning_ = subs_->last_handler_error();
      msg_.handler_errors = subs_->handler_errors();
    }
    msg_.status = error_.empty() ? 1 : 2;
    msg_.message = error_.empty() ? warning_ : error_;
    lcm_.publish(channel::kHealth, &msg_);
  }

 private:
  lcm::LCM& lcm_;
  const Subscriptions* subs_ = nullptr;
  health_t msg_{};
  std::string error_, warning_;
  int64_t last_ = 0;
};

}  // namespace davil
