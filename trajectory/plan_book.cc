#include "trajectory/plan_book.h"

#include "node/sender_time.h"

namespace davil {

bool PlanBook::add(int64_t episode, Plan plan, int64_t sent_utime, int64_t running) {
  if (running >= 0 && episode < running) return false;
  auto known = plans_.find(episode);
  if (known != plans_.end()) {
    if (episode == running || sent_utime == kTrusted || !supersedes(sent_utime, known->second.utime)) return false;
    known->second = {std::move(plan), sent_utime};
    return true;
  }
  plans_.emplace(episode, Sent{std::move(plan), sent_utime});
  while (plans_.size() > kKept) {  // keep the running episode's and the nearest ones after it
    auto last = std::prev(plans_.end());
    plans_.erase(last->first == running ? plans_.begin() : last);
  }
  return true;
}

bool PlanBook::drop_older_than(int64_t episode, int64_t state_utime, int64_t running) {
  if (episode == running) return false;
  auto p = plans_.find(episode);
  if (p == plans_.end() || p->second.utime == kTrusted || p->second.utime >= state_utime - kFutureSlackUs) return false;
  plans_.erase(p);
  return true;
}

const Plan* PlanBook::find(int64_t episode) const {
  auto p = plans_.find(episode);
  return p == plans_.end() ? nullptr : &p->second.plan;
}

}  // namespace davil
