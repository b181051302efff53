#include "node/realtime.h"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "node/flags.h"

namespace davil {

std::string enable_realtime(const char* process, const RealtimeOptions& o) {
  std::string applied;
  sched_param sp{};
  sp.sched_priority = o.priority;
  if (sched_setscheduler(0, SCHED_FIFO, &sp) == 0) {
    applied += "SCHED_FIFO " + std::to_string(o.priority);
  } else {
    std::fprintf(stderr, "%s: warning: --rt: SCHED_FIFO %d not permitted (%s); running at normal priority "
                 "(run as root, or grant CAP_SYS_NICE / raise RLIMIT_RTPRIO: ulimit -r %d)\n",
                 process, o.priority, std::strerror(errno), o.priority);
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    applied += applied.empty() ? "mlockall" : ", mlockall";
  } else {
    std::fprintf(stderr, "%s: warning: --rt: mlockall failed (%s); memory may page (raise RLIMIT_MEMLOCK: ulimit -l unlimited)\n",
                 process, std::strerror(errno));
  }
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) == 0)
      applied += ", CPU " + std::to_string(o.cpu);
    else
      std::fprintf(stderr, "%s: warning: --rt: cannot pin to CPU %d (%s)\n", process, o.cpu, std::strerror(errno));
  }
  if (!applied.empty()) std::fprintf(stderr, "%s: real time: %s\n", process, applied.c_str());
  return applied;
}

void add_realtime_flags(Flags& flags) {
  flags.add_bool("rt", "real-time scheduling: SCHED_FIFO, memory locked (a warning names what is not permitted)");
  flags.add("rt-priority", "50", "--rt: SCHED_FIFO priority 1..99");
  flags.add("cpu", "-1", "--rt: pin to this CPU (-1: no pinning)");
}

void realtime_from_flags(const Flags& flags, const char* process) {
  if (!flags.on("rt")) return;
  RealtimeOptions rt;
  rt.priority = int(flags.integer("rt-priority"));
  rt.cpu = int(flags.integer("cpu"));
  if (rt.priority < 1 || rt.priority > 99) throw std::invalid_argument("--rt-priority must be in 1..99");
  enable_realtime(process, rt);
}

}  // namespace davil
