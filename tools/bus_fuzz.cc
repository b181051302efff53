// bus_fuzz: floods an LCM URL with hostile traffic at --rate messages per second for --duration
// seconds, then prints how many of each kind it sent. Two sources, mixed by --kinds:
// synthetic messages (fuzz/fuzz_traffic.h) and mutations of the group's own packets, captured
// from the bus for --capture seconds before the flood (fuzz/packet_mutator.h: replays, flipped
// bytes, truncations, appends). For the fuzz tests: a live group must survive it, place its
// object and count what it rejected.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>

#include "node/bus.h"
#include "node/flags.h"
#include "node/run_id.h"
#include "fuzz/fuzz_traffic.h"
#include "fuzz/packet_mutator.h"

namespace {
std::atomic<bool> stop{false};
}

int main(int argc, char** argv) {
  std::signal(SIGTERM, [](int) { stop = true; });  // stopped early: still print what was sent
  std::signal(SIGINT, [](int) { stop = true; });
  davil::Flags flags("bus_fuzz", "Floods an LCM bus with malformed and foreign messages on every channel.");
  flags.add("lcm-url", "", "the bus to flood (ttl=0)");
  flags.add("rate", "12000", "messages per second");
  flags.add("duration", "10", "seconds");
  flags.add("seed", "1", "random seed");
  flags.add("kinds", "synthetic,replay,flip,truncate,append", "what to send, any of: synthetic, replay, flip, truncate, append");
  flags.add("capture", "1", "seconds of the group's own traffic to capture first (for replay/flip/truncate/append)");
  davil::add_run_id_flag(flags);
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    if (flags.str("lcm-url").empty()) throw std::invalid_argument("--lcm-url is required");
    lcm::LCM bus(flags.str("lcm-url"));
    davil::require_good(bus, flags.str("lcm-url"));
    davil::FuzzTraffic traffic(uint64_t(flags.integer("seed")), davil::run_id_from_flags(flags));
    const std::string kinds = flags.str("kinds");
    const bool synthetic = ("," + kinds + ",").find(",synthetic,") != std::string::npos;
    davil::PacketMutator mutator(uint64_t(flags.integer("seed")) * 7 + 1, kinds);
    const double rate = flags.num("rate", 1e-3, 1e7);
    using Clock = std::chrono::steady_clock;
    if (mutator.mutates()) {
      // Capture: every packet of the contract's channels (the raw bytes, as they were sent).
      static const char* channels[] = {davil::channel::kArmState, davil::channel::kTorqueCmd, davil::channel::kPlan,
                                       davil::channel::kStiffness, davil::channel::kControllerStatus,
                                       davil::channel::kControllerStatus10Hz, davil::channel::kTaskRequest, davil::channel::kHealth};
      struct Capture {
        davil::PacketMutator* m;
        void on(const lcm::ReceiveBuffer* rb, const std::string& ch) { m->capture(ch, rb->data, int(rb->data_size)); }
      } cap{&mutator};
      std::vector<lcm::Subscription*> subs;
      for (const char* ch : channels) subs.push_back(bus.subscribe(ch, &Capture::on, &cap));
      const auto until = Clock::now() + std::chrono::duration<double>(flags.num("capture", 0.01, 3600));
      while (Clock::now() < until && !stop) bus.handleTimeout(10);
      for (auto* sub : subs) bus.unsubscribe(sub);
      std::printf("bus_fuzz: captured %zu packets\n", mutator.captured());
      if (mutator.captured() == 0) throw std::runtime_error("captured no packets to mutate: is a group running on this URL?");
    }
    const auto t0 = Clock::now();
    const auto end = t0 + std::chrono::duration<double>(flags.num("duration", 0, 1e6));
    std::map<std::string, long long> sent;
    long long n = 0;
    while (Clock::now() < end && !stop) {
      // Keep to the rate: send what is due, then sleep a millisecond.
      const double due = rate * std::chrono::duration<double>(Clock::now() - t0).count();
      while (double(n) < due) {
        davil::FuzzMessage m = mutator.ready() && (!synthetic || n % 2) ? mutator.next() : traffic.next();
        bus.publish(m.channel, m.bytes.data(), unsigned(m.bytes.size()));
        ++sent[m.kind];
        ++n;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("bus_fuzz: %lld messages in %.1f s (%.0f/s):", n, s, double(n) / s);
    for (const auto& [k, v] : sent) std::printf(" %s %lld,", k.c_str(), v);
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bus_fuzz: %s\n", e.what());
    return 2;
  }
  return 0;
}
