// episode: runs one pick-and-place episode on a running process group over LCM. Waits until the
// named processes report healthy, sends the TASK_REQUEST, waits for the controller to report the
// episode done, and prints the episode's metrics, first of all "tracking error: <metres>".
// Exit codes: 0 episode completed, 2 bad flags/task, 3 timeout (what was missing is printed),
// 5 a second publisher of this run's ARM_STATE (the controller says so on HEALTH).
#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/health_t.hpp>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "node/arm_state_msg.h"
#include "episode/episode_end.h"
#include "env/episode_runner.h"
#include "env/workspace.h"
#include "node/bus.h"
#include "node/health_silence.h"
#include "node/flags.h"
#include "node/run_id.h"
#include "node/sender_time.h"
#include "node/task_confirmation.h"
#include "trajectory/plan_msg.h"

using namespace davil;

namespace {
// Hears only its own group (run id): another group on the same URL cannot finish its episode.
struct Listener {
  RunFilter run;
  std::set<std::string> healthy;
  std::string stop_reason;
  int64_t episode = -1;
  bool reset_seen = false;
  EpisodeEnd end{-1};
  HealthSilence silence;
  void on_health(const lcm::ReceiveBuffer*, const std::string&, const health_t* h) {
    // A process of another run is not ours; one that has heard no run yet (0) will lock onto ours.
    if (h->run_id != 0 && run.id() != 0 && h->run_id != run.id()) return;
    // Only a HEALTH sent now says a process is alive: a replayed or corrupted copy of an old one
    // (a flood of them) must neither keep a dead process looking alive nor add a made-up name.
    if (h->run_id == run.id() && std::llabs(h->utime - wall_us()) <= kFutureSlackUs) silence.heard(h->process, monotonic_us());
    if (h->status == 1) healthy.insert(h->process);
    else if (h->status == 2) std::fprintf(stderr, "episode: %s reports: %s\n", h->process.c_str(), h->message.c_str());
    // Another publisher of this run's states: the episode cannot be trusted; stop the group.
    if (h->status == 2 && h->message.find("second ARM_STATE publisher") != std::string::npos && h->run_id == run.id())
      stop_reason = h->process + " reports " + h->message;
  }
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* s) {
    if (!usable(*s) || !run.accept(s->run_id)) return;  // a corrupt state says nothing
    if (s->episode == episode) reset_seen = true;
  }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const controller_status_t* s) {
    if (run.accept(s->run_id)) end.offer(*s);  // replays and corrupted copies: episode/episode_end.h
  }
};
}  // namespace

int main(int argc, char** argv) {
  Flags flags("episode", "Runs one pick-and-place episode over LCM and prints its tracking error.");
  flags.add("lcm-url", "udpm://239.255.76.67:7667?ttl=0", "LCM bus (keep ttl=0)");
  flags.add("object", "chair", "chair, crate, laptop, monitor, stockpot, stool");
  flags.add("mass", "1", "kg: 0.5, 1, 2.5, 5");
  flags.add("seed", "1", "task seed (goal and waypoint height)");
  flags.add("grasp", "0", "grasp pair");
  flags.add("episode", "1", "episode id (must differ from the previous episode on this bus)");
  flags.add("wait-healthy", "sim_server,trajectory,controller", "processes that must report healthy first ('' = none)");
  flags.add("timeout", "120", "seconds to wait for the episode (wall clock)");
  add_run_id_flag(flags);
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    Scene scene({default_models_dir(), flags.str("object"), flags.num("mass")});
    Task task = make_task(flags.str("object"), flags.num("mass"), flags.integer("seed"), int(flags.integer("grasp")), flags.integer("episode"));
    GraspTable::load(GraspTable::default_path()).pair(task.object, task.grasp_pair);  // clear error now
    std::string url = flags.str("lcm-url");
    lcm::LCM lcm(url);
    require_good(lcm, url);
    Listener l;
    l.run = RunFilter(run_id_from_flags(flags));
    l.episode = task.episode;
    l.end = EpisodeEnd(task.episode);
    Subscriptions subs;
    subs.add(lcm, channel::kHealth, &l, &Listener::on_health);
    subs.add(lcm, channel::kArmState, &l, &Listener::on_state);
    // The decimated status: the result and the done stage, without a wake-up every tick.
    subs.add(lcm, channel::kControllerStatus10Hz, &l, &Listener::on_status);
    const int64_t deadline = monotonic_us() + int64_t(flags.num("timeout", 0.001, 1e6) * 1e6);
    std::set<std::string> need;
    std::stringstream names(flags.str("wait-healthy"));
    for (std::string n; std::getline(names, n, ',');)
      if (!n.empty()) need.insert(n);
    auto missing = [&] {
      std::string m;
      for (const auto& n : need)
        if (!l.healthy.count(n)) m += (m.empty() ? "" : ", ") + n;
      return m;
    };
    while (!missing().empty() || l.run.id() == 0) {  // without --run-id: the run of the first state heard
      lcm.handleTimeout(20);
      if (monotonic_us() > deadline) {
        std::fprintf(stderr, "episode: timeout waiting for %s\n",
                     missing().empty() ? "an ARM_STATE (no --run-id given: the run is taken from the sim)"
                                       : ("healthy: " + missing()).c_str());
        return 3;
      }
    }
    task_request_t req = to_msg(task);
    req.run_id = l.run.id();
    int64_t last_req = 0;
    while (!l.end.done()) {
      int64_t now = monotonic_us();
      // Resent until the controller reports the episode: a request lost on a flooded bus is not
      // fatal, and the sim and trajectory ignore repeats of the episode they run.
      if (l.end.statuses() == 0 && now - last_req > 500000) {
        publish_task(lcm, channel::kTaskRequest, req);  // as two copies: node/task_confirmation.h
        last_req = now;
      }
      lcm.handleTimeout(20);
      for (const auto& c : l.silence.changes(monotonic_us())) {
        if (c.silent)
          std::fprintf(stderr, "episode: no HEALTH from %s for %.1f s: it or the link to it is down (the robot side holds the arms on its own)\n",
                       c.process.c_str(), double(c.silent_us) * 1e-6);
        else
          std::fprintf(stderr, "episode: %s heard again after %.1f s\n", c.process.c_str(), double(c.silent_us) * 1e-6);
      }
      if (!l.stop_reason.empty()) {
        std::fprintf(stderr, "episode: stopping the group: %s\n", l.stop_reason.c_str());
        return 5;
      }
      if (now > deadline) {
        std::fprintf(stderr, "episode: timeout: %s\n",
                     !l.reset_seen ? "sim_server never reset to this episode"
                                   : (l.end.statuses() == 0 ? "no CONTROLLER_STATUS for this episode" : "the episode did not finish"));
        return 3;
      }
    }
    const controller_status_t& s = l.end.last();
    std::printf("tracking error: %.6f\n", s.tracking_error);
    if (l.run.rejected()) std::printf("ignored %lld messages of other runs\n", (long long)l.run.rejected());
    std::printf("object %s %.1f kg, seed %lld: %s%s, max object error %.4f m, end-effector errors %.4f / %.4f m, "
                "infeasible QP ticks %lld, torque digest %016llx, %lld status messages (10 Hz)\n",
                task.object.c_str(), task.mass, (long long)task.seed, s.success ? "placed" : "NOT placed",
                s.dropped ? " (dropped)" : "", s.max_object_error, s.ee_tracking_error[0], s.ee_tracking_error[1],
                (long long)s.infeasible_ticks, (unsigned long long)s.torque_digest, (long long)l.end.statuses());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "episode: %s\n", e.what());
    return 2;
  }
}
