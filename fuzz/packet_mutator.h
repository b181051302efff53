// Mutations of a group's own captured packets, for the flood fuzz: byte-identical replays,
// copies with bytes flipped after the type fingerprint (length fields, run id, ticks and values
// alike), truncated copies and copies with bytes appended. Unlike FuzzTraffic's synthetic
// messages these carry the group's real run id and plausible values, so they reach the
// consumers' logic, not just their run filter.
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fuzz/fuzz_traffic.h"

namespace davil {

class PacketMutator {
 public:
  enum Kind { kReplay, kFlip, kTruncate, kAppend, kKinds };
  static const char* name(Kind k);
  // kinds: comma-separated names (replay, flip, truncate, append); throws naming an unknown one.
  PacketMutator(uint64_t seed, const std::string& kinds);
  void capture(const std::string& channel, const void* data, int size);
  size_t captured() const { return pool_.size(); }
  bool mutates() const { return !kinds_.empty(); }  // any kind but synthetic asked for
  bool ready() const { return !pool_.empty() && !kinds_.empty(); }
  FuzzMessage next();  // requires ready()

 private:
  struct Packet {
    std::string channel;
    std::vector<uint8_t> bytes;
  };
  std::mt19937_64 rng_;
  std::vector<Kind> kinds_;
  std::vector<Packet> pool_;
  static constexpr size_t kMaxPool = 20000;
};

}  // namespace davil
