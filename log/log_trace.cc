#include "log/log_trace.h"

#include "node/safe_decode.h"

#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/task_request_t.hpp>
#include <davil/torque_command_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "node/arm_state_msg.h"
#include "env/tick_trace.h"
#include "node/bus.h"
#include "log/log_file.h"

namespace davil {

namespace {
struct LoggedTask {
  std::string object;
  double mass = 0;
  long long seed = 0;
};
}  // namespace

LogTrace trace_from_log(const std::string& path, long long episode) {
  const auto log = open_log(path);
  LogTrace out;
  std::map<long long, LoggedTask> tasks;       // by episode
  std::set<long long> ended;             // episodes whose done status was seen
  std::map<long long, Vector14d> tau;    // by state tick, the latest command (cleared per episode)
  struct Squeeze { double internal, margin; };
  std::map<long long, Squeeze> squeeze;  // by state tick: the state's internal force and joint margin
  while (const lcm::LogEvent* ev = log->readNextEvent()) {
    ++out.events;
    if (ev->channel == channel::kTaskRequest) {
      task_request_t m{};
      if (!safe_decode(ev->data, ev->datalen, &m)) { ++out.undecodable; continue; }
      tasks[m.episode] = {m.object, m.mass, m.seed};
    } else if (ev->channel == channel::kArmState) {
      arm_state_t m{};
      if (!safe_decode(ev->data, ev->datalen, &m) || !usable(m)) continue;  // counted by the controller, not here
      const ArmStateView v = view_of(m);
      squeeze[m.tick] = {internal_force(v.tool, v.wrench), joint_limit_margin(v.q, panda_limits())};
      if (squeeze.size() > 64) squeeze.erase(squeeze.begin());
    } else if (ev->channel == channel::kTorqueCmd) {
      torque_command_t m{};
      if (!safe_decode(ev->data, ev->datalen, &m) || m.num_joints != 14) { ++out.undecodable; continue; }
      Vector14d t;
      bool finite = true;
      for (int j = 0; j < 14; ++j) finite = finite && std::isfinite(t[j] = m.tau[size_t(j)]);
      if (!finite) { ++out.undecodable; continue; }
      tau[m.state_tick] = t;
      if (tau.size() > 64) tau.erase(tau.begin());  // a command is matched within a few ticks
    } else if (ev->channel == channel::kControllerStatus) {
      controller_status_t m{};
      if (!safe_decode(ev->data, ev->datalen, &m)) { ++out.undecodable; continue; }
      if (episode >= 0 && m.episode != episode) continue;
      // The episode ends at its first "done" status, as an in-process episode does; the
      // controller's statuses while the group idles after it are not part of it.
      if (m.stage == kDone) ended.insert(m.episode);
      if (ended.count(m.episode)) continue;
      auto t = tau.find(m.state_tick);
      if (t == tau.end()) { ++out.unmatched_status; continue; }
      TraceRow r;
      auto task = tasks.find(m.episode);
      if (task != tasks.end()) {
        r.object = task->second.object;
        r.mass = task->second.mass;
        r.seed = task->second.seed;
      } else {
        r.object = "unknown";
      }
      r.tick = m.state_tick;
      r.stage = m.stage;
      for (int i = 0; i < 6; ++i) r.k[i] = m.k[0][i];
      r.tau = t->second;
      r.object_error = m.object_error;
      r.qp_status = m.qp_status;
      auto sq = squeeze.find(m.state_tick);  // NaN when the log lost the state
      if (sq != squeeze.end()) r.internal_force = sq->second.internal, r.joint_limit_margin = sq->second.margin;
      if (!r.k.allFinite() || !std::isfinite(r.object_error)) { ++out.undecodable; continue; }
      out.rows.push_back(r);
    }
  }
  require_events(path, out.events);
  return out;
}

}  // namespace davil
