// LCM helpers shared by every process. Latest<T> keeps the newest message of one channel (the
// Drake pattern): control loops read the latest value and never queue old ones. Decode errors
// (wrong fingerprint: a type changed) are counted, not fatal.
#pragma once
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

// The subscriptions of one process, decoded here rather than by lcm-cpp: a message that does
// not decode (random bytes, truncated, another type on the channel) is counted, where lcm-cpp
// would print a line to stderr for each - thousands a second under a flood, on the 1 kHz path.
class Subscriptions {
 public:
  template <class M, class Owner>
  void add(lcm::LCM& lcm, const std::string& channel, Owner* owner,
           void (Owner::*fn)(const lcm::ReceiveBuffer*, const std::string&, const M*)) {
    auto t = std::make_unique<Thunk<M, Owner>>();
    t->owner = owner;
    t->fn = fn;
    t->undecodable = &undecodable_;
    lcm.subscribeFunction(channel, &Thunk<M, Owner>::on, t.get());
    thunks_.push_back(std::move(t));
  }
  int64_t undecodable() const { return undecodable_; }

 private:
  struct Base {
    virtual ~Base() = default;
  };
  template <class M, class Owner>
  struct Thunk : Base {
    Owner* owner = nullptr;
    void (Owner::*fn)(const lcm::ReceiveBuffer*, const std::string&, const M*) = nullptr;
    int64_t* undecodable = nullptr;
    M msg{};
    static void on(const lcm::ReceiveBuffer* rb, const std::string& ch, Thunk* t) {
      if (t->msg.decode(rb->data, 0, int(rb->data_size)) < 0) {
        ++*t->undecodable;
        return;
      }
      (t->owner->*(t->fn))(rb, ch, &t->msg);
    }
  };
  std::vector<std::unique_ptr<Base>> thunks_;
  int64_t undecodable_ = 0;
};

// The multicast TTL a udpm:// URL asks for: 0 when it names none (LCM's default), -1 when the
// value is not a plain number.
inline int bus_ttl(const std::string& url) {
  size_t q = url.find('?');
  if (url.rfind("udpm://", 0) != 0 || q == std::string::npos) return 0;
  for (size_t i = q + 1; i < url.size();) {
    size_t amp = url.find('&', i);
    std::string opt = url.substr(i, amp == std::string::npos ? std::string::npos : amp - i);
    if (opt.rfind("ttl=", 0) == 0) {
      std::string v = opt.substr(4);
      if (v.empty() || v.size() > 3 || v.find_first_not_of("0123456789") != std::string::npos) return -1;
      return std::stoi(v);
    }
    if (amp == std::string::npos) break;
    i = amp + 1;
  }
  return 0;
}

// Opens an LCM bus and fails loudly if the URL is unusable. A TTL above 0 is allowed (a hardware
// driver may live on another host) but said out loud: the traffic then leaves this machine.
inline void require_good(lcm::LCM& lcm, const std::string& url) {
  if (!lcm.good()) throw std::runtime_error("cannot open LCM bus '" + url + "'");
  if (bus_ttl(url) != 0)
    std::fprintf(stderr, "warning: LCM bus '%s' does not have ttl=0: its multicast traffic can leave this host\n",
                 url.c_str());
}

// Handles every message already waiting, without blocking.
inline void drain(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

// Waits up to timeout_us for a message on either bus (the same one twice is fine) and handles
// what arrived. Returns true if something was handled.
bool handle_either(lcm::LCM& a, lcm::LCM& b, int64_t timeout_us);

// Standard channel names (the message contract in the README).
namespace channel {
inline const char* kArmState = "ARM_STATE";
inline const char* kTorqueCmd = "TORQUE_CMD";
inline const char* kPlan = "PLAN";
inline const char* kStiffness = "STIFFNESS";
inline const char* kControllerStatus = "CONTROLLER_STATUS";
// The same messages decimated: every 100th tick and every change of stage (so the done stage
// arrives at once). For processes that want the episode's progress and result, not every tick.
inline const char* kControllerStatus10Hz = "CONTROLLER_STATUS_10HZ";
inline const char* kTaskRequest = "TASK_REQUEST";
inline const char* kHealth = "HEALTH";
}  // namespace channel

}  // namespace davil
