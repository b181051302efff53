#include "episode/episode_end.h"

#include "node/sender_time.h"
#include "trajectory/plan.h"

namespace davil {

void EpisodeEnd::offer(const controller_status_t& s) {
  if (done_ || s.episode != episode_) return;
  if (statuses_ == 0 ? s.utime > wall_us() + kFutureSlackUs : !supersedes(s.utime, last_.utime)) return;
  const bool confirms = statuses_ > 0 && last_.stage == kDone && s.stage == kDone && s.tick > last_.tick;
  last_ = s;
  ++statuses_;
  done_ = confirms;
}

}  // namespace davil
