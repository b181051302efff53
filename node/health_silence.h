// Which processes of a group have gone quiet: HEALTH comes at 10 Hz, so one silent for
// kSilentUs (5 periods) is down or cut off (a link between hosts, say), and saying so names the
// reason a carry goes on without it. Each change is reported once, and again when it is back.
// A name is watched once heard twice, kConfirmUs or more apart: a real process sends HEALTH every
// 100 ms, a corrupted copy (its name's bytes flipped: "sim_seruer") is heard once. Watching such
// names would report them "down" half a second later, and fill the table before a real process
// that starts late (a restarted policy_server) is heard. The caller passes only HEALTH sent now
// (its utime within the clock slack of ours): a flood's corrupted copies repeat the same flip
// often enough for a name to be heard twice, and replays of a dead process's old HEALTH must
// not keep it looking alive.
#pragma once
#include <cstdint>
#include <deque>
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
  static constexpr size_t kMaxCandidates = 4096;
  static constexpr int64_t kConfirmUs = 50000;
  void heard(const std::string& process, int64_t now_us) {
    if (!seen_.count(process)) {
      auto c = candidates_.find(process);
      if (c == candidates_.end()) {
        if (order_.size() >= kMaxCandidates) {  // the oldest goes: seconds of a flood's names
          candidates_.erase(order_.front());
          order_.pop_front();
        }
        candidates_.emplace(process, now_us);
        order_.push_back(process);
        return;
      }
      if (now_us - c->second < kConfirmUs || seen_.size() >= kMaxProcesses) return;
      candidates_.erase(c);  // its entry in order_ stays until it comes round (erase is a no-op then)
    }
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
  std::map<std::string, int64_t> candidates_;  // heard once: name -> when
  std::deque<std::string> order_;               // candidates in the order first heard
  std::vector<Change> back_;
};

}  // namespace davil
