// EpisodeEnd: has the controller finished the episode, judged from its CONTROLLER_STATUS stream
// as an outside observer hears it (the episode tool)? Statuses only advance by their sender's
// clock (sender_time.h), so replays and most corrupted copies are dropped. The rule is on the
// utime alone, not on the tick: a corrupted copy whose tick was flipped far ahead, once taken as
// the newest, would otherwise make every later real status look old and the episode never end.
// A copy whose utime was flipped into the allowed second ahead can still be taken; it holds
// real statuses off for at most that second, and its stage may read "done" by corruption. So
// "done" counts only when two statuses in a row say it, the second later in tick and utime:
// the controller keeps publishing done statuses (10 Hz) after the plan ends, a corrupted copy
// has no such successor.
#pragma once
#include <davil/controller_status_t.hpp>

#include <cstdint>

namespace davil {

class EpisodeEnd {
 public:
  explicit EpisodeEnd(int64_t episode) : episode_(episode) {}
  // A status of our run (the caller filters runs). Ignored unless of our episode and newest.
  void offer(const controller_status_t& s);
  bool done() const { return done_; }
  int64_t statuses() const { return statuses_; }   // taken as newest (this episode)
  const controller_status_t& last() const { return last_; }  // the newest (done(): the confirming one)

 private:
  int64_t episode_;
  controller_status_t last_{};
  int64_t statuses_ = 0;
  bool done_ = false;
};

}  // namespace davil
