// bus_probe: is a process group alive on this LCM URL? Listens for HEALTH for --ms milliseconds
// and prints the processes heard (with the tick they report); exit 0 if none, 1 if some. The
// launchers call it before starting a group, so a second group never shares a bus with a live
// one.
#include <davil/health_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <map>

#include "node/bus.h"
#include "node/flags.h"

int main(int argc, char** argv) {
  davil::Flags flags("bus_probe", "Reports the processes alive (HEALTH heard) on an LCM URL; exit 1 if any.");
  flags.add("lcm-url", "udpm://239.255.76.67:7667?ttl=0", "LCM bus");
  flags.add("ms", "600", "how long to listen (HEALTH is published at 10 Hz)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  lcm::LCM lcm(flags.str("lcm-url"));
  if (!lcm.good()) {
    std::fprintf(stderr, "bus_probe: cannot open LCM URL '%s'\n", flags.str("lcm-url").c_str());
    return 2;
  }
  std::map<std::string, int64_t> heard;
  struct H {
    std::map<std::string, int64_t>* heard;
    void on(const lcm::ReceiveBuffer*, const std::string&, const davil::health_t* h) { (*heard)[h->process] = h->tick; }
  } handler{&heard};
  davil::Subscriptions subs;
  subs.add(lcm, davil::channel::kHealth, &handler, &H::on);
  const int64_t end = davil::monotonic_us() + int64_t(flags.num("ms", 0, 1e9) * 1000);
  while (davil::monotonic_us() < end) lcm.handleTimeout(20);
  for (const auto& [p, tick] : heard) std::printf("%s (tick %lld)\n", p.c_str(), (long long)tick);
  return heard.empty() ? 0 : 1;
}
