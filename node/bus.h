// LCM helpers shared by every process: subscriptions decoded safely and counted, the bus's TTL,
// non-blocking handling, the channel names.
#pragma once
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "node/rt_clock.h"
#include "node/safe_decode.h"

namespace davil {

// The subscriptions of one process, decoded here (safe_decode) rather than by lcm-cpp: a message
// that does not decode (random bytes, truncated, a lying length field, another type on the
// channel) is counted, where lcm-cpp would throw or print a line for each. A handler's exception
// is caught and counted here: one that unwound through LCM's C dispatch would skip the free of
// the message being handled and leave liblcm's receive ring broken (DESIGN.md section 10).
class Subscriptions {
 public:
  Subscriptions() = default;
  Subscriptions(const Subscriptions&) = delete;
  Subscriptions& operator=(const Subscriptions&) = delete;
  ~Subscriptions() {  // LCM must not call into a thunk that is gone
    for (auto& t : thunks_)
      if (t->lcm && t->sub) t->lcm->unsubscribe(t->sub);
  }
  // Returns LCM's subscription (e.g. to bound its queue: setQueueCapacity).
  template <class M, class Owner>
  lcm::Subscription* add(lcm::LCM& lcm, const std::string& channel, Owner* owner,
                         void (Owner::*fn)(const lcm::ReceiveBuffer*, const std::string&, const M*)) {
    auto t = std::make_unique<Thunk<M, Owner>>();
    t->owner = owner;
    t->fn = fn;
    t->subs = this;
    t->channel = channel;
    t->lcm = &lcm;
    t->sub = lcm.subscribeFunction(channel, &Thunk<M, Owner>::on, t.get());
    lcm::Subscription* sub = t->sub;
    thunks_.push_back(std::move(t));
    return sub;
  }
  int64_t undecodable() const { return undecodable_; }
  int64_t handler_errors() const { return handler_errors_; }
  const std::string& last_handler_error() const { return last_handler_error_; }
  // Delivers bytes to this process's handlers of `channel` as if LCM had received them (the
  // fuzz targets and tests drive a node's handlers this way, without a socket).
  void deliver(const std::string& channel, const void* data, int size) {
    lcm::ReceiveBuffer rb{const_cast<void*>(data), uint32_t(size < 0 ? 0 : size), 0};
    for (auto& t : thunks_)
      if (t->channel == channel) t->handle(&rb, channel);
  }

 private:
  struct Base {
    virtual ~Base() = default;
    virtual void handle(const lcm::ReceiveBuffer* rb, const std::string& ch) = 0;
    Subscriptions* subs = nullptr;
    std::string channel;
    lcm::LCM* lcm = nullptr;
    lcm::Subscription* sub = nullptr;
  };
  template <class M, class Owner>
  struct Thunk : Base {
    Owner* owner = nullptr;
    void (Owner::*fn)(const lcm::ReceiveBuffer*, const std::string&, const M*) = nullptr;
    M msg{};
    void handle(const lcm::ReceiveBuffer* rb, const std::string& ch) override {
      if (!safe_decode(rb->data, int(rb->data_size), &msg)) {
        ++subs->undecodable_;
        return;
      }
      try {
        (owner->*fn)(rb, ch, &msg);
      } catch (const std::exception& e) {
        subs->handler_failed(ch, e.what());
      } catch (...) {
        subs->handler_failed(ch, "unknown exception");
      }
    }
    static void on(const lcm::ReceiveBuffer* rb, const std::string& ch, Thunk* t) { t->handle(rb, ch); }
  };
  void handler_failed(const std::string& ch, const char* what) {
    ++handler_errors_;
    last_handler_error_ = "handler of " + ch + " failed: " + what;
    if (handler_errors_ <= 10 || handler_errors_ % 1000 == 0)
      std::fprintf(stderr, "%s (%lld so far; message dropped)\n", last_handler_error_.c_str(), (long long)handler_errors_);
  }
  std::vector<std::unique_ptr<Base>> thunks_;
  int64_t undecodable_ = 0, handler_errors_ = 0;
  std::string last_handler_error_;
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
