// The trace of a live run from its lcm-logger file (LCM's own log reader): each
// CONTROLLER_STATUS (stage, K, object error of the state it answered) joined with the
// TORQUE_CMD that answered the same state, labelled with the episode's TASK_REQUEST (object,
// mass, seed). Rows in log order; the same CSV as an in-process trace (env/tick_trace.h).
// Events that do not decode, or carry non-finite values, are skipped and counted.
#pragma once
#include <string>
#include <vector>

#include "env/tick_trace.h"

namespace davil {

struct LogTrace {
  std::vector<TraceRow> rows;
  long long events = 0, undecodable = 0, unmatched_status = 0;
};

// Throws std::runtime_error naming the file when it cannot be opened as an LCM log.
LogTrace trace_from_log(const std::string& path, long long episode = -1);  // -1: every episode

}  // namespace davil
