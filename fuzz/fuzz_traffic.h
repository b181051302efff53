// Hostile traffic for the bus fuzz test: on every channel of the contract, messages that a
// correct process must survive and reject - random bytes, truncated messages, well-formed
// messages with NaN, Inf, huge or negative values, wrong array sizes, a foreign or no run id,
// far ticks. Messages that carry the group's own run id (`run_id`, when given) are always
// invalid in some field, so that a correct group rejects every one of them; a plausible state
// of the group's own run would be a second publisher, which the group stops on (tested apart).
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace davil {

struct FuzzMessage {
  std::string channel;
  std::vector<uint8_t> bytes;
  const char* kind = "";
};

class FuzzTraffic {
 public:
  FuzzTraffic(uint64_t seed, int64_t run_id) : rng_(seed), run_id_(run_id) {}
  FuzzMessage next();

 private:
  double bad_value();         // NaN, +-Inf, +-1e300, -1
  int64_t foreign_run();      // any run but ours (and sometimes 0)
  std::mt19937_64 rng_;
  int64_t run_id_;
};

}  // namespace davil
