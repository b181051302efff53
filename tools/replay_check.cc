// replay_check: feeds a recorded log's PLAN, STIFFNESS and ARM_STATE to the controller listening
// on --lcm-url (a fresh one, on a private bus: tools/launch/replay.sh --check starts it) and compares
// every torque it sends with the logged one (log/log_replay.h). Exit 0: every compared torque
// bit-identical; 1: a difference (the first differing tick is printed); 2: an error; 3:
// inconclusive - identical up to a state the log misses, different after it (the controller
// keeps a little state, e.g. the posture latched at grasp contact, that a missing state moves).
#include <cstdio>
#include <stdexcept>

#include "node/bus.h"
#include "node/flags.h"
#include "log/log_replay.h"

int main(int argc, char** argv) {
  davil::Flags flags("replay_check", "Replays a log's controller inputs to a fresh controller and compares its torques with the log's.");
  flags.add("log", "", "lcm-logger file");
  flags.add("lcm-url", "", "the private bus the fresh controller listens on");
  flags.add("timeout-ms", "1000", "wait this long for each answer");
  flags.add_bool("print-await", "print the policy period the log's STIFFNESS decisions were made at (controller --await-stiffness N; 0: none) and exit");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    if (flags.on("print-await")) {
      std::printf("%lld\n", davil::stiffness_period(flags.str("log")));
      return 0;
    }
    if (flags.str("log").empty() || flags.str("lcm-url").empty()) throw std::invalid_argument("--log and --lcm-url are required");
    lcm::LCM bus(flags.str("lcm-url"));
    davil::require_good(bus, flags.str("lcm-url"));
    const davil::ReplayReport r = davil::replay_check(flags.str("log"), bus, int(flags.integer("timeout-ms", 1, 86400000)));
    std::printf("replay check: %lld states fed, %lld logged torque commands compared, %lld bit-identical, %lld unanswered",
                r.states, r.compared, r.identical, r.unanswered);
    if (r.state_gaps)
      std::printf("; the log misses %lld states (lcm-logger loss), so %lld logged commands had nothing to compare against",
                  r.state_gaps, r.state_missing);
    std::printf("\n");
    if (r.unanswered) std::printf("the first unanswered command answered state tick %lld\n", r.first_unanswered_tick);
    if (r.compared == 0) throw std::runtime_error("no logged TORQUE_CMD was answered: is a controller listening on " + flags.str("lcm-url") + "?");
    if (r.first_diff_tick >= 0) {
      std::printf("first difference at state tick %lld, joint %d: logged %.17g Nm, replayed %.17g Nm; largest difference %.3g Nm\n",
                  r.first_diff_tick, r.first_diff_joint + 1, r.first_logged, r.first_replayed, r.max_abs_diff);
      if (r.first_gap_tick >= 0 && r.first_gap_tick < r.first_diff_tick) {
        std::printf("inconclusive: identical up to tick %lld, the first state the log misses; record again (a complete log "
                    "compares exactly)\n", r.first_gap_tick);
        return 3;
      }
      return 1;
    }
    if (r.unanswered) return 1;
    std::printf("every torque identical\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "replay_check: %s\n", e.what());
    return 2;
  }
  return 0;
}
