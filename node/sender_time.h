// "What supersedes must be later by its sender's clock." A corrupted or replayed copy of a
// message carries the utime of the original, so a consumer that lets a message replace an
// earlier one (a new task, a newer decision, a newer status) only when its utime is later than
// the one it replaces drops copies, whatever else in them was flipped. A utime from the future
// (a flipped high byte) would lock out every real message after it, so it is refused too: more
// than kFutureSlackUs ahead of this host's wall clock (hosts of one group keep their clocks
// within that, e.g. by NTP).
#pragma once
#include <cstdint>

#include "node/rt_clock.h"

namespace davil {

inline constexpr int64_t kFutureSlackUs = 1000000;

inline bool supersedes(int64_t utime, int64_t replaced_utime) {
  return utime > replaced_utime && utime <= wall_us() + kFutureSlackUs;
}

}  // namespace davil
