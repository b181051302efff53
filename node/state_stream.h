// StateStream: is an incoming ARM_STATE the next state of the one stream the controller serves?
// LCM has no notion of sender, so everything on ARM_STATE with our run id arrives here: our sim's
// states, its lockstep republishes, a replay of our own earlier packets, corrupted copies, and
// possibly a second live publisher (a duplicated driver). Only the last one must stop the group.
//
// - next: the stream advances, its utime later than the head's. Within an episode by one tick,
//   or by more when the publisher's own clock (utime) says that much time passed (lost packets,
//   or our own pause: states queued while we were stopped arrive in a burst and then the stream
//   jumps to the present; judging the jump by our receive clock would call it implausible). The
//   publisher's clock is trusted only as far as its offset to ours (the smallest receive delay
//   seen) allows: a utime from the future (a corrupted copy) cannot buy a jump.
// - republished / replayed: the same tick with the same values as a state already seen
//   (byte-identical or a lockstep republish). Counted and dropped quietly.
// - stale: behind the stream (an older tick or episode) and not verifiable or contradicting,
//   but old by the publisher's clock: a replay of a packet we never saw, or a corrupted copy.
//   Counted and dropped quietly.
// - implausible: ahead further than the publisher's clock allows. Counted and dropped.
// - Evidence of a second live publisher: states of our run that are not ours, sent "now"
//   (utime within kFreshUs of our newest state) and forming their own advancing tick stream.
//   kLiveChain of them in a row make second_publisher() true. A single corrupted copy, however
//   its bytes were flipped, never does.
// - The publisher's clock stepped (NTP, a VM resumed): utime is its wall clock, so after a step
//   of more than kClockSlackUs every next state looks ahead of its clock or from the future, and
//   the controller would answer none of them again. kReanchorChain states in a row that are
//   refused only by their utime, with nothing accepted meanwhile, and that continue the head's
//   tick (by our clock) and each other's (by theirs; a lockstep republish counts), are our
//   stream on its new clock: the last is the next state and the clock offset is learned again
//   (clock_steps()). Our own states keep coming beside a second publisher's, so its chain never
//   grows.
//
// Knows no LCM: the controller node feeds it what it decoded; tests feed it directly.
#pragma once
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

namespace davil {

struct StateKey {
  int64_t episode = 0;
  int64_t tick = 0;
  int64_t utime = 0;    // publisher clock, us
  uint64_t values = 0;  // hash of what a republish repeats exactly (joint state, object pose)
  int64_t received_us = 0;  // our monotonic clock when it arrived
};

enum class StateVerdict { kNext, kRepublished, kReplayed, kStale, kImplausible };
const char* to_string(StateVerdict v);

class StateStream {
 public:
  static constexpr int64_t kFreshUs = 100000;  // "sent now": within 100 ms of our newest state
  static constexpr int kLiveChain = 20;        // 20 ms of another publisher's 1 kHz stream
  static constexpr int kEpisodesKept = 3;      // replays of the last episodes stay recognisable
  static constexpr int64_t kClockSlackUs = 5000;
  static constexpr int64_t kMaxRecordedTick = 200000;  // 200 s of ticks per episode (4.8 MB)
  static constexpr int kReanchorChain = 5;  // 5 ms in real time; 250 ms of lockstep republishes

  // What s is. Records nothing (call accept(s) once the state is answered), but the sender time
  // of the head when it is republished (what supersedes the head must be later than that), and
  // the chains of second-publisher and clock-step evidence.
  StateVerdict classify(const StateKey& s);
  // s is the stream's new head (answered): remembered for recognising later copies.
  void accept(const StateKey& s);
  bool has_head() const { return has_head_; }
  const StateKey& head() const { return head_; }

  bool second_publisher() const { return second_publisher_; }
  const std::string& evidence() const { return evidence_; }
  int64_t replayed() const { return replayed_; }
  int64_t stale() const { return stale_; }
  int64_t implausible() const { return implausible_; }
  int64_t contradicting() const { return contradicting_; }
  int64_t clock_steps() const { return clock_steps_; }
  // The last step of the publisher's clock learned (us; > 0: its clock went forward).
  int64_t last_clock_step_us() const { return last_clock_step_us_; }

 private:
  struct Seen {
    int64_t utime = 0;
    uint64_t values = 0;
    bool valid = false;
  };
  const Seen* find(int64_t episode, int64_t tick) const;
  // A state that is not ours: evidence of a live publisher if fresh and chained, else stale.
  StateVerdict not_ours(const StateKey& s, StateVerdict quiet, const char* what);

  // utime that s's receipt allows, given the publisher's clock offset seen so far.
  bool from_future(const StateKey& s) const;
  // s was refused only by its utime: one more link of a clock-step chain? kNext once it is long
  // enough (then accept(s) learns the new offset).
  StateVerdict clock_step_link(const StateKey& s, StateVerdict refused);

  bool has_head_ = false;
  StateKey head_;
  int64_t min_delay_us_ = 0;  // smallest received_us - utime of the accepted states
  std::deque<std::pair<int64_t, std::vector<Seen>>> episodes_;  // (episode, seen[tick])
  // The other stream being pieced together from fresh states that are not ours.
  int64_t live_episode_ = -1, live_tick_ = -1;
  int live_run_ = 0;
  bool second_publisher_ = false;
  std::string evidence_;
  int64_t replayed_ = 0, stale_ = 0, implausible_ = 0, contradicting_ = 0;
  // The clock-step chain: its length, its last link, and the smallest receive delay in it.
  int step_run_ = 0;
  StateKey step_last_;
  int64_t step_min_delay_us_ = 0;
  bool reanchor_ = false;  // classify() said kNext by the chain: accept() learns its offset
  int64_t clock_steps_ = 0, last_clock_step_us_ = 0;
};

}  // namespace davil
