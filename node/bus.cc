#include "node/bus.h"

#include <poll.h>

namespace davil {

bool handle_either(lcm::LCM& a, lcm::LCM& b, int64_t timeout_us) {
  pollfd p[2] = {{a.getFileno(), POLLIN, 0}, {b.getFileno(), POLLIN, 0}};
  const nfds_t n = &a == &b ? 1 : 2;
  timespec ts{timeout_us / 1000000, (timeout_us % 1000000) * 1000};
  if (ppoll(p, n, &ts, nullptr) <= 0) return false;
  if (p[0].revents & POLLIN) a.handle();
  if (n == 2 && (p[1].revents & POLLIN)) b.handle();
  return true;
}

}  // namespace davil
