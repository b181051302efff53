#include "node/run_id.h"

#include <cstdio>
#include <random>
#include <stdexcept>

#include "node/flags.h"

namespace davil {

int64_t random_run_id() {
  std::random_device rd;
  uint64_t v = 0;
  while (v == 0) v = (uint64_t(rd()) << 32) ^ uint64_t(rd());
  return int64_t(v);
}

void add_run_id_flag(Flags& flags) {
  flags.add("run-id", "0", "this group's run id, 16 hex digits (the launcher passes one to every process); 0: lock onto the first run heard; random: a new one");
}

int64_t run_id_from_flags(const Flags& flags) {
  const std::string t = flags.str("run-id");
  if (t == "random") return random_run_id();
  if (t == "0") return 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(t.c_str(), &end, 16);
  if (t.empty() || t.size() > 16 || *end != '\0' || v == 0)
    throw std::invalid_argument("--run-id: '" + t + "' is not 1-16 hex digits (non-zero), 0 or random");
  return int64_t(v);
}

bool RunFilter::accept(int64_t id, const char* process) {
  if (accept(id)) return true;
  if (rejected_ == 1 || rejected_ % 10000 == 0)
    std::fprintf(stderr, "%s: ignoring messages of run %s (ours: %s), %lld so far\n", process, run_id_text(id).c_str(),
                 run_id_text(id_).c_str(), (long long)rejected_);
  return false;
}

std::string run_id_text(int64_t id) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)id);
  return b;
}

}  // namespace davil
