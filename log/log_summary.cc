#include "log/log_summary.h"

#include "node/safe_decode.h"

#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/torque_command_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "node/bus.h"
#include "log/log_file.h"

namespace davil {

namespace {
// The tick a message of this channel belongs to; nullopt for channels without one. A message
// that does not decode counts as undecodable and adds no tick.
struct Tick {
  int64_t tick = 0, episode = 0;
};

template <class M>
std::optional<Tick> decode_tick(const lcm::LogEvent& ev, bool* bad, int64_t M::*tick, int64_t M::*episode) {
  M m{};
  if (!safe_decode(ev.data, ev.datalen, &m)) {
    *bad = true;
    return std::nullopt;
  }
  return Tick{m.*tick, episode ? m.*episode : 0};
}

std::optional<Tick> tick_of(const lcm::LogEvent& ev, bool* bad) {
  const std::string& c = ev.channel;
  if (c == channel::kArmState) return decode_tick<arm_state_t>(ev, bad, &arm_state_t::tick, &arm_state_t::episode);
  if (c == channel::kTorqueCmd)
    return decode_tick<torque_command_t>(ev, bad, &torque_command_t::state_tick, nullptr);
  if (c == channel::kControllerStatus || c == channel::kControllerStatus10Hz)
    return decode_tick<controller_status_t>(ev, bad, &controller_status_t::state_tick, &controller_status_t::episode);
  return std::nullopt;
}
}  // namespace

LogSummary summarise_log(const std::string& path) {
  const auto log = open_log(path);
  LogSummary out;
  while (const lcm::LogEvent* ev = log->readNextEvent()) {
    ++out.events;
    ChannelSummary& c = out.channels[ev->channel];
    if (c.messages++ == 0) c.first_us = ev->timestamp;
    c.last_us = ev->timestamp;
    bool bad = false;
    const std::optional<Tick> t = tick_of(*ev, &bad);
    if (bad) ++c.undecodable;
    if (!t) continue;
    if (!c.has_ticks) {
      c.has_ticks = true;
      c.first_tick = t->tick;
      c.min_step = INT64_MAX;
      c.max_step = INT64_MIN;
    } else if (t->episode == c.last_episode) {  // a reset starts the ticks again: not a step
      const int64_t step = t->tick - c.last_tick;
      c.min_step = std::min(c.min_step, step);
      c.max_step = std::max(c.max_step, step);
    }
    if (c.episodes == 0 || t->episode != c.last_episode) ++c.episodes;
    c.last_episode = t->episode;
    c.last_tick = t->tick;
  }
  require_events(path, out.events);
  return out;
}

std::string to_text(const LogSummary& s) {
  std::string t;
  char line[256];
  for (const auto& [name, c] : s.channels) {
    const double span = double(c.last_us - c.first_us) * 1e-6;
    std::snprintf(line, sizeof line, "%-24s %8lld messages  %7.2f s  %8.1f Hz", name.c_str(), c.messages, span,
                  span > 0 ? double(c.messages - 1) / span : 0.0);
    t += line;
    if (c.has_ticks && c.min_step <= c.max_step) {
      std::snprintf(line, sizeof line, "  ticks %lld..%lld step %lld..%lld in %lld episode%s", (long long)c.first_tick,
                    (long long)c.last_tick, (long long)c.min_step, (long long)c.max_step, c.episodes,
                    c.episodes == 1 ? "" : "s");
      t += line;
    }
    if (c.undecodable > 0) t += "  (" + std::to_string(c.undecodable) + " undecodable)";
    t += "\n";
  }
  return t;
}

}  // namespace davil
