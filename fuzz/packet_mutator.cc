#include "fuzz/packet_mutator.h"

#include <sstream>
#include <stdexcept>

namespace davil {

const char* PacketMutator::name(Kind k) {
  switch (k) {
    case kReplay: return "replay";
    case kFlip: return "flip";
    case kTruncate: return "truncate";
    case kAppend: return "append";
    default: return "?";
  }
}

PacketMutator::PacketMutator(uint64_t seed, const std::string& kinds) : rng_(seed) {
  std::stringstream in(kinds);
  for (std::string k; std::getline(in, k, ',');) {
    if (k.empty() || k == "synthetic") continue;  // bus_fuzz's own kind, not ours
    bool found = false;
    for (int i = 0; i < kKinds; ++i)
      if (k == name(Kind(i))) {
        kinds_.push_back(Kind(i));
        found = true;
      }
    if (!found) throw std::invalid_argument("unknown mutation '" + k + "': valid are synthetic, replay, flip, truncate, append");
  }
}

void PacketMutator::capture(const std::string& channel, const void* data, int size) {
  if (size <= 8) return;
  Packet p{channel, std::vector<uint8_t>(static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + size)};
  if (pool_.size() < kMaxPool) pool_.push_back(std::move(p));
  else pool_[rng_() % kMaxPool] = std::move(p);  // keeps a uniform sample of a long capture
}

FuzzMessage PacketMutator::next() {
  const Packet& p = pool_[rng_() % pool_.size()];
  const Kind k = kinds_[rng_() % kinds_.size()];
  FuzzMessage m{p.channel, p.bytes, name(k)};
  std::vector<uint8_t>& b = m.bytes;
  switch (k) {
    case kReplay: break;
    case kFlip: {  // 1-4 bytes after the fingerprint; half the time within the first 64 (ids, ticks, lengths)
      const int n = 1 + int(rng_() % 4);
      for (int i = 0; i < n; ++i) {
        const size_t span = rng_() % 2 ? std::min<size_t>(64, b.size() - 8) : b.size() - 8;
        b[8 + rng_() % span] ^= uint8_t(1 + rng_() % 255);
      }
      break;
    }
    case kTruncate: b.resize(8 + rng_() % (b.size() - 8)); break;
    case kAppend: {
      const size_t n = 1 + rng_() % 64;
      for (size_t i = 0; i < n; ++i) b.push_back(uint8_t(rng_()));
      break;
    }
    default: break;
  }
  return m;
}

}  // namespace davil
