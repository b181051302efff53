#include "node/state_stream.h"

#include <algorithm>
#include <cstdio>

namespace davil {

const char* to_string(StateVerdict v) {
  switch (v) {
    case StateVerdict::kNext: return "next";
    case StateVerdict::kRepublished: return "republished";
    case StateVerdict::kReplayed: return "replayed";
    case StateVerdict::kStale: return "stale";
    case StateVerdict::kImplausible: return "implausible";
  }
  return "?";
}

const StateStream::Seen* StateStream::find(int64_t episode, int64_t tick) const {
  if (tick < 0) return nullptr;
  for (const auto& [e, seen] : episodes_)
    if (e == episode) return size_t(tick) < seen.size() && seen[size_t(tick)].valid ? &seen[size_t(tick)] : nullptr;
  return nullptr;
}

StateVerdict StateStream::not_ours(const StateKey& s, StateVerdict quiet, const char* what) {
  const bool fresh = s.utime > head_.utime - kFreshUs && s.utime < head_.utime + kFreshUs;
  if (!fresh) return quiet;
  // Chained: the same episode as the last such state, a later tick, at most a few ticks on.
  const bool chained = s.episode == live_episode_ && s.tick > live_tick_ && s.tick <= live_tick_ + 5;
  live_run_ = chained ? live_run_ + 1 : 1;
  live_episode_ = s.episode;
  live_tick_ = s.tick;
  if (live_run_ >= kLiveChain && !second_publisher_) {
    second_publisher_ = true;
    char b[240];
    std::snprintf(b, sizeof b, "%d fresh states in a row that are not this stream's (%s; last: tick %lld episode %lld, ours at tick %lld episode %lld)",
                  live_run_, what, (long long)s.tick, (long long)s.episode, (long long)head_.tick, (long long)head_.episode);
    evidence_ = b;
  }
  return quiet;
}

bool StateStream::from_future(const StateKey& s) const {
  return has_head_ && s.received_us - s.utime < min_delay_us_ - kClockSlackUs;
}

StateVerdict StateStream::classify(const StateKey& s) {
  if (!has_head_) return StateVerdict::kNext;
  if (s.episode > head_.episode) {  // a new episode starts at any tick, later in time
    if (s.utime > head_.utime && !from_future(s)) return StateVerdict::kNext;
    ++implausible_;
    return clock_step_link(s, not_ours(s, StateVerdict::kImplausible, "a later episode at an earlier or future time"));
  }
  if (s.episode == head_.episode && s.tick == head_.tick) {
    if (s.values == head_.values) {
      ++replayed_;
      // The head sent again at a later utime (a lockstep republish, every 50 ms while it waits):
      // what comes next must be later than that. Else a corrupted copy of a republish - its
      // episode or tick bytes flipped, its utime a real, recent one - would pass for the next
      // state (measured: a policy_server "joined" episode 44 at start-up and stopped deciding).
      if (s.utime > head_.utime && !from_future(s)) head_.utime = s.utime;
      step_run_ = 0;  // the publisher still waits on our head: nothing ahead of it is real yet
      return StateVerdict::kRepublished;
    }
    ++contradicting_;
    return not_ours(s, StateVerdict::kStale, "the same tick with other values");
  }
  if (s.episode == head_.episode && s.tick > head_.tick) {
    const int64_t gap = s.tick - head_.tick;
    const int64_t elapsed_ms = (s.utime - head_.utime) / 1000;  // the publisher's own clock
    if (s.utime > head_.utime && !from_future(s) && (gap == 1 || gap <= elapsed_ms + 5)) return StateVerdict::kNext;
    ++implausible_;
    return clock_step_link(s, not_ours(s, StateVerdict::kImplausible, "ticks ahead of the publisher's clock"));
  }
  // Behind: an older tick of this episode, or an older episode.
  if (const Seen* seen = find(s.episode, s.tick)) {
    if (seen->values == s.values) {
      ++replayed_;
      // The same values sent again now, long after the original: a live publisher repeating
      // our history (a duplicated deterministic sim) is harmless until it goes its own way.
      return StateVerdict::kReplayed;
    }
    ++contradicting_;
    ++stale_;
    return not_ours(s, StateVerdict::kStale, "a past tick with other values");
  }
  ++stale_;
  return not_ours(s, StateVerdict::kStale, "behind this stream, never seen");
}

StateVerdict StateStream::clock_step_link(const StateKey& s, StateVerdict refused) {
  const int64_t delay = s.received_us - s.utime;
  // The chain starts where our stream would be by now: the head's next ticks by our own clock
  // (a forged jump is far ahead of it), or a new episode's first ticks.
  const bool starts = s.episode > head_.episode ? s.tick <= kReanchorChain
                                                : s.tick - head_.tick <= (s.received_us - head_.received_us) / 1000 + 5;
  const StateKey& p = step_last_;
  const int64_t gap = s.tick - p.tick;
  const bool links = step_run_ > 0 && s.episode == p.episode && gap >= 0 && (gap > 0 || s.values == p.values) &&
                     s.utime > p.utime && gap <= (s.utime - p.utime) / 1000 + 5 && gap <= (s.received_us - p.received_us) / 1000 + 5 &&
                     delay >= step_min_delay_us_ - kClockSlackUs;
  if (links) {
    ++step_run_;
    step_min_delay_us_ = std::min(step_min_delay_us_, delay);
  } else if (starts) {
    step_run_ = 1;
    step_min_delay_us_ = delay;
  } else {
    step_run_ = 0;
    return refused;
  }
  step_last_ = s;
  if (step_run_ < kReanchorChain) return refused;
  reanchor_ = true;
  return StateVerdict::kNext;
}

void StateStream::accept(const StateKey& s) {
  if (has_head_ && s.episode == head_.episode && s.tick == head_.tick) return;
  const int64_t delay = s.received_us - s.utime;
  if (reanchor_ && s.episode == step_last_.episode && s.tick == step_last_.tick && s.utime == step_last_.utime) {
    // The publisher's clock stepped: its offset to ours is learned again, from the chain.
    const int64_t learned = std::min(step_min_delay_us_, delay);
    last_clock_step_us_ = min_delay_us_ - learned;
    ++clock_steps_;
    min_delay_us_ = learned;
    live_run_ = 0;  // the chain was ours, not another publisher's
  } else {
    min_delay_us_ = has_head_ ? std::min(min_delay_us_, delay) : delay;
  }
  reanchor_ = false;
  step_run_ = 0;
  has_head_ = true;
  head_ = s;
  if (episodes_.empty() || episodes_.back().first != s.episode) {
    episodes_.emplace_back(s.episode, std::vector<Seen>());
    episodes_.back().second.reserve(16384);
    while (episodes_.size() > size_t(kEpisodesKept)) episodes_.pop_front();
  }
  if (s.tick < 0 || s.tick > kMaxRecordedTick) return;  // never sized from a hostile tick
  auto& seen = episodes_.back().second;
  if (size_t(s.tick) >= seen.size()) seen.resize(size_t(s.tick) + 1);
  seen[size_t(s.tick)] = {s.utime, s.values, true};
}

}  // namespace davil
