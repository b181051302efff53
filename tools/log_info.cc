// log_info: what an lcm-logger file holds, per channel (log/log_summary.h).
// usage: log_info --log FILE
#include <cstdio>
#include <stdexcept>

#include "node/flags.h"
#include "log/log_summary.h"

int main(int argc, char** argv) {
  davil::Flags flags("log_info", "Per channel of an lcm-logger file: messages, rate, and the ticks and tick steps it carries.");
  flags.add("log", "", "lcm-logger file");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    if (flags.str("log").empty()) throw std::invalid_argument("--log is required");
    const davil::LogSummary s = davil::summarise_log(flags.str("log"));
    std::printf("%s: %lld events\n%s", flags.str("log").c_str(), s.events, davil::to_text(s).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "log_info: %s\n", e.what());
    return 2;
  }
  return 0;
}
