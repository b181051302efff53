// LCM helpers shared by every process. Latest<T> keeps the newest message of one channel (the
// Drake pattern): control loops read the latest value and never queue old ones. Decode errors
// (wrong fingerprint: a type changed) are counted, not fatal.
#pragma once
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "node/rt_clock.h"

namespace davil {

template <class T>
class Latest {
 public:
  Latest(lcm::LCM& lcm, const std::string& channel) {
    sub_ = lcm.subscribe(channel, &Latest::on_message, this);
  }
  bool has() const { return count_ > 0; }
  const T& msg() const { return msg_; }
  int64_t count() const { return count_; }
  int64_t received_us() const { return received_us_; }  // monotonic

 private:
  void on_message(const lcm::ReceiveBuffer*, const std::string&, const T* m) {
    msg_ = *m;
    ++count_;
    received_us_ = monotonic_us();
  }
  lcm::Subscription* sub_ = nullptr;
  T msg_{};
  int64_t count_ = 0;
  int64_t received_us_ = 0;
};

// Opens an LCM bus and fails loudly if the URL is unusable.
inline void require_good(lcm::LCM& lcm, const std::string& url) {
  if (!lcm.good()) throw std::runtime_error("cannot open LCM bus '" + url + "'");
}

// Handles every message already waiting, without blocking.
inline void drain(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

// Standard channel names (the message contract in the README).
namespace channel {
inline const char* kArmState = "ARM_STATE";
inline const char* kTorqueCmd = "TORQUE_CMD";
inline const char* kPlan = "PLAN";
inline const char* kStiffness = "STIFFNESS";
inline const char* kControllerStatus = "CONTROLLER_STATUS";
inline const char* kTaskRequest = "TASK_REQUEST";
inline const char* kHealth = "HEALTH";
}  // namespace channel

}  // namespace davil
