// Which processes of a group have gone quiet: HEALTH comes at 10 Hz, so one silent for
// kSilentUs (5 periods) is down or cut off (a link between hosts, say), and saying so names the
// reason a carry goes on without it. Each change is reported once, and again when it is back.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace davil {

class HealthSilence {
 public:
  static constexpr int64_t kSilentUs = 500000;
  struct Change {
    std::string process;
    bool silent;         // true: went quiet; false: heard again
    int64_t silent_us;   // how long it was quiet (for "heard again")
  };
  static constexpr size_t kMaxProcesses = 16;  // a flood of made-up names cannot grow it
  void heard(const std::string& process, int64_t now_us) {
    if (!seen_.count(process) && seen_.size() >= kMaxProcesses) return;
    Entry& e = seen_[process];
    if (e.silent) back_.push_back({process, false, now_us - e.last_us});
    e.last_us = now_us;
    e.silent = false;
  }
  // The changes since the last call, "went quiet" ones decided at now_us.
  std::vector<Change> changes(int64_t now_us) {
    std::vector<Change> out;
    out.swap(back_);
    for (auto& [p, e] : seen_)
      if (!e.silent && now_us - e.last_us > kSilentUs) {
        e.silent = true;
        out.push_back({p, true, now_us - e.last_us});
      }
    return out;
  }

 private:
  struct Entry {
    int64_t last_us = 0;
    bool silent = false;
  };
  std::map<std::string, Entry> seen_;
  std::vector<Change> back_;
};

}  // namespace davil
