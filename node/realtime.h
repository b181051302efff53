// Real-time scheduling for a 1 kHz process (--rt): SCHED_FIFO at `priority`, all memory locked
// (no page faults in the loop), optionally pinned to one CPU. Each step that is not permitted
// (no CAP_SYS_NICE / RLIMIT_RTPRIO, RLIMIT_MEMLOCK too small, no such CPU) is skipped with a
// warning naming it and what to do; the process runs on, best effort. Returns what was applied.
#pragma once
#include <string>

namespace davil {

struct RealtimeOptions {
  int priority = 50;  // SCHED_FIFO 1..99 (below the kernel's own threaded IRQs at 50 is usual)
  int cpu = -1;       // pin to this CPU; -1: no pinning
};

std::string enable_realtime(const char* process, const RealtimeOptions& o);

class Flags;
// The --rt, --rt-priority and --cpu flags of the 1 kHz processes, and acting on them (throws
// std::invalid_argument for a priority outside 1..99).
void add_realtime_flags(Flags& flags);
void realtime_from_flags(const Flags& flags, const char* process);

}  // namespace davil
