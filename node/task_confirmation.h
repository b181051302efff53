// A task request starts an episode: the sim resets the arms and the object, the trajectory
// drops its plan. Episodes only advance and a request must supersede the running one by its
// sender's clock (sender_time.h), which drops replays and most corrupted copies. Not all: a copy
// of our own request with a byte of its episode and a byte of its utime flipped can land in the
// second of sender time that supersedes() allows, and one such packet would reset the arms
// mid-carry (and leave the episode tool waiting for an episode that no longer runs). So a new
// task is acted on only when two copies agree: same fields but the utime, sent at two different
// utimes. One corrupted packet never has a twin; the sender's two copies do. Senders send each
// request twice (publish_task); a copy lost on a flooded bus is made up by the next resend.
#pragma once
#include <davil/task_request_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <vector>

namespace davil {

class TaskConfirmation {
 public:
  // m is a request that supersedes the running task (the caller has checked episode and utime).
  // True when it confirms the pending copy: act on it. Else it becomes the pending copy.
  bool offer(const task_request_t& m);
  // The running task changed (or the caller acted): a pending copy of an older request is void.
  void clear() { pending_.clear(); }
  int64_t unconfirmed() const { return unconfirmed_; }  // copies that found no twin (so far)

 private:
  std::vector<uint8_t> pending_;  // encoded without its utime
  int64_t pending_utime_ = 0;
  int64_t unconfirmed_ = 0;
};

// Publishes a task request as its two copies (utimes wall_us() and one later).
void publish_task(lcm::LCM& lcm, const std::string& channel, task_request_t m);

}  // namespace davil
