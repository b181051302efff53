#include "node/task_confirmation.h"

#include "node/rt_clock.h"

namespace davil {
namespace {
std::vector<uint8_t> without_utime(task_request_t m) {
  m.utime = 0;
  std::vector<uint8_t> b(size_t(m.getEncodedSize()));
  m.encode(b.data(), 0, int(b.size()));
  return b;
}
}  // namespace

bool TaskConfirmation::offer(const task_request_t& m) {
  std::vector<uint8_t> b = without_utime(m);
  if (!pending_.empty() && b == pending_ && m.utime != pending_utime_) {
    pending_.clear();
    return true;
  }
  if (!pending_.empty()) ++unconfirmed_;  // the pending copy is replaced before its twin came
  pending_ = std::move(b);
  pending_utime_ = m.utime;
  return false;
}

void publish_task(lcm::LCM& lcm, const std::string& channel, task_request_t m) {
  m.utime = wall_us();
  lcm.publish(channel, &m);
  m.utime += 1;  // a distinct sender time: the twin of the first copy, not a replay of it
  lcm.publish(channel, &m);
}

}  // namespace davil
