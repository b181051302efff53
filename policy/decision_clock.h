// DecisionClock: when a stiffness source decides - at tick 0 of an episode and every
// period_ticks of simulated time after it. One rule for the in-process sources (PolicyCore, the
// reward audit's ScoredStiffness) and the policy_server, whose decisions must land on the same
// ticks for a lockstep run over LCM to reproduce the in-process one.
#pragma once
#include <cstdint>

namespace davil {

struct DecisionClock {
  int64_t period_ticks = 50;

  bool due(int64_t tick) const { return tick % period_ticks == 0; }
  // Decision ticks 0, p, 2p, ... before `tick`: what a source joining there has missed.
  int64_t decisions_before(int64_t tick) const { return tick > 0 ? (tick + period_ticks - 1) / period_ticks : 0; }
  // The clock of a rate in decisions per second of simulated time (1 ms ticks), rounded to whole
  // ticks; throws std::invalid_argument outside (0, 1000] Hz.
  static DecisionClock at_rate(double hz);
};

}  // namespace davil
