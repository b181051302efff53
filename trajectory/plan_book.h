// PlanBook: the plans a consumer of PLAN holds, by episode (the controller, the policy_server).
// A plan is made by the trajectory from the first state of its episode, so on a bus with
// corrupted copies:
// - plans of a few episodes are kept, so a copy naming another episode cannot push the running
//   one's out;
// - until its episode starts, a plan is replaced by one sent later (sender_time.h): a corrupted
//   copy of an old plan, its episode byte flipped to the next episode, must not keep the real
//   plan out when it comes;
// - once its episode runs, the plan is fixed;
// - when the episode's first state arrives, a plan sent more than the clock slack between hosts
//   (kFutureSlackUs) before it is a copy of an older plan: dropped, and the episode waits for
//   its real one.
// The in-process wiring's plans are trusted (kTrusted): the first is kept, none is dropped.
#pragma once
#include <cstdint>
#include <map>

#include "trajectory/plan.h"

namespace davil {

class PlanBook {
 public:
  static constexpr int64_t kTrusted = INT64_MIN;
  static constexpr size_t kKept = 4;
  // running: the episode that runs (its plan fixed), -1 before the first. False: not taken.
  bool add(int64_t episode, Plan plan, int64_t sent_utime, int64_t running);
  // The first state of `episode` (not running) was sent at state_utime: true if its plan was dropped.
  bool drop_older_than(int64_t episode, int64_t state_utime, int64_t running);
  const Plan* find(int64_t episode) const;

 private:
  struct Sent {
    Plan plan;
    int64_t utime = kTrusted;
  };
  std::map<int64_t, Sent> plans_;
};

}  // namespace davil
