// log2csv: the per-tick trace CSV (env/tick_trace.h) of a live run from its lcm-logger file, so
// tools/analysis/plot_trace.py draws the stiffness and torque figures of a run over LCM as of one in
// process. usage: log2csv --log FILE --out TRACE.csv [--episode N]
#include <cstdio>
#include <fstream>

#include "node/flags.h"
#include "log/log_trace.h"

int main(int argc, char** argv) {
  davil::Flags flags("log2csv", "Writes the per-tick trace (stage, K, torques, object error) of an lcm-logger file as CSV.");
  flags.add("log", "", "lcm-logger file (tools/launch/pick_place.sh --log FILE)");
  flags.add("out", "", "trace CSV to write");
  flags.add("episode", "-1", "only this episode (default: every episode in the log)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    if (flags.str("log").empty() || flags.str("out").empty()) throw std::invalid_argument("--log and --out are required");
    const davil::LogTrace t = davil::trace_from_log(flags.str("log"), flags.integer("episode"));
    if (t.rows.empty())
      throw std::runtime_error("no CONTROLLER_STATUS with a matching TORQUE_CMD in '" + flags.str("log") + "' (" +
                               std::to_string(t.events) + " events)");
    std::ofstream out(flags.str("out"));
    if (!out) throw std::runtime_error("cannot write '" + flags.str("out") + "'");
    out << davil::trace_csv_header() << "\n";
    for (const auto& r : t.rows) out << davil::to_csv(r) << "\n";
    std::printf("log2csv: %zu ticks from %lld events (%lld undecodable, %lld status without command) -> %s\n", t.rows.size(),
                t.events, t.undecodable, t.unmatched_status, flags.str("out").c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "log2csv: %s\n", e.what());
    return 2;
  }
  return 0;
}
