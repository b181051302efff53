#include "log/log_replay.h"

#include "node/safe_decode.h"

#include <davil/arm_state_t.hpp>
#include <davil/stiffness_t.hpp>
#include <davil/torque_command_t.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "node/bus.h"
#include "log/log_file.h"

namespace davil {

namespace {
struct Answers {
  std::map<long long, std::vector<double>> tau;  // by state tick
  void on(const lcm::ReceiveBuffer*, const std::string&, const torque_command_t* m) {
    if (m->num_joints == 14) tau[m->state_tick] = m->tau;
  }
};
}  // namespace

ReplayReport replay_check(const std::string& log_path, lcm::LCM& bus, int answer_timeout_ms) {
  const auto log = open_log(log_path);
  Answers answers;
  Subscriptions subs;
  subs.add(bus, channel::kTorqueCmd, &answers, &Answers::on);
  ReplayReport r;
  long long last_state = -1, last_compared = -1;
  std::map<long long, bool> fed;  // state ticks published, recent ones
  std::vector<std::pair<std::string, std::vector<uint8_t>>> pending;  // inputs since the last answer
  while (const lcm::LogEvent* ev = log->readNextEvent()) {
    const std::string& ch = ev->channel;
    if (ch == channel::kPlan || ch == channel::kStiffness || ch == channel::kArmState) {
      if (ch == channel::kArmState) {
        arm_state_t s;
        if (safe_decode(ev->data, ev->datalen, &s)) {
          if (last_state >= 0 && s.tick > last_state + 1) {
            if (r.first_gap_tick < 0) r.first_gap_tick = last_state + 1;
            r.state_gaps += s.tick - last_state - 1;
          }
          if (s.tick < last_state) last_state = -1;  // a new episode
          last_state = s.tick;
          fed[s.tick] = true;
          if (fed.size() > 256) fed.erase(fed.begin());
        }
        ++r.states;
      }
      bus.publish(ch, ev->data, unsigned(ev->datalen));
      const uint8_t* bytes = static_cast<const uint8_t*>(ev->data);
      pending.emplace_back(ch, std::vector<uint8_t>(bytes, bytes + ev->datalen));
      while (bus.handleTimeout(0) > 0) {
      }
    } else if (ch == channel::kTorqueCmd) {
      torque_command_t logged;
      if (!safe_decode(ev->data, ev->datalen, &logged) || logged.num_joints != 14) continue;
      if (logged.state_tick == last_compared) {  // the live controller answered a republished state twice
        ++r.repeated;
        continue;
      }
      if (!fed.count(logged.state_tick)) {  // the logger missed the state this command answered
        ++r.state_missing;
        continue;
      }
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(answer_timeout_ms);
      auto it = answers.tau.find(logged.state_tick);
      // UDP may drop a message on the private bus too: the inputs since the last answer are
      // published again every 50 ms until the answer comes (the controller answers a state once,
      // as it does a state the simulator republishes).
      auto resend = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
      while (it == answers.tau.end() && std::chrono::steady_clock::now() < deadline) {
        bus.handleTimeout(5);
        it = answers.tau.find(logged.state_tick);
        if (it == answers.tau.end() && std::chrono::steady_clock::now() > resend) {
          for (const auto& [c, b] : pending) bus.publish(c, b.data(), unsigned(b.size()));
          resend = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
        }
      }
      pending.clear();
      if (it == answers.tau.end()) {
        if (r.unanswered == 0) r.first_unanswered_tick = logged.state_tick;
        ++r.unanswered;
        continue;
      }
      ++r.compared;
      last_compared = logged.state_tick;
      bool same = true;
      for (int j = 0; j < 14; ++j) {
        const double a = logged.tau[size_t(j)], b = it->second[size_t(j)];
        if (std::memcmp(&a, &b, sizeof a) != 0) {
          if (same && r.first_diff_tick < 0) {
            r.first_diff_tick = logged.state_tick;
            r.first_diff_joint = j;
            r.first_logged = a;
            r.first_replayed = b;
          }
          same = false;
          if (std::isfinite(a) && std::isfinite(b)) r.max_abs_diff = std::max(r.max_abs_diff, std::abs(a - b));
        }
      }
      r.identical += same;
      answers.tau.erase(answers.tau.begin(), std::next(it));  // answered states are not asked again
    }
  }
  return r;
}

long long stiffness_period(const std::string& log_path) {
  const auto log = open_log(log_path);
  long long g = 0, n = 0, events = 0;
  while (const lcm::LogEvent* ev = log->readNextEvent()) {
    ++events;
    if (ev->channel != channel::kStiffness) continue;
    stiffness_t m;
    if (!safe_decode(ev->data, ev->datalen, &m) || m.state_tick <= 0) continue;
    g = std::gcd(g, (long long)m.state_tick);
    ++n;
  }
  require_events(log_path, events);
  return n >= 2 ? g : 0;
}

}  // namespace davil
