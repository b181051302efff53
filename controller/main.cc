// controller: joint torque commands for both arms from ARM_STATE, over LCM.
#include "controller/controller_node.h"
#include "controller/grasp_posture.h"
#include "controller/stiffness_tank.h"
#include "controller/task_controller.h"
#include "node/flags.h"
#include "node/process.h"
#include "node/realtime.h"
#include "node/run_id.h"

int main(int argc, char** argv) {
  davil::Flags flags("controller", "Answers every ARM_STATE with a TORQUE_CMD; reports HEALTH.");
  davil::ControllerNodeOptions o;
  flags.add("lcm-url", o.lcm_url, "LCM bus (keep ttl=0: traffic stays on this host)");
  flags.add("mode", "qp", "qp (QP variable impedance), ic (conventional impedance), ic-osc (impedance with operational-space damping) or hold (gravity compensation)");
  flags.add("solver", o.solver, "qp mode: dual (Goldfarb-Idnani, default) or slsqp (NLopt reference, slow)");
  flags.add("limit-rows", "braking", "qp mode: the joint limit rows - paper (one step or horizon ahead, as printed) or braking (plus each joint's braking bounds and the torque rate limit: docs/controller.md)");
  flags.add("loop-delay-ticks", "0", "ticks between the state a command answers and its first tick of effect: 0 (ideal simulator) or 1 (libfranka; sim_server --condition real)");
  flags.add("bandwidth", "auto", "qp mode, rad/s: K is scaled down until the impedance's fastest mode is at most this (docs/controller.md) - auto (160 with a loop delay, else none) or off");
  flags.add("task-space", "cooperative", "qp mode: the impedance task while the object is held - per-hand (the paper's, one impedance per hand) or cooperative (K on the object's motion, a soft capped impedance between the hands: docs/controller.md)");
  flags.add("posture", "plan", "qp mode: the posture reference - plan (the grasp's posture on the approach, then the postures along the plan's path to the goal's: docs/controller.md), grasp (the grasp's, then the posture at contact held) or start (the episode's first posture, then the contact's)");
  flags.add("load-feedforward", "on", "every mode but hold: on feeds the plan's object weight forward while it is carried, half at each hand (a payload in the gravity model, as libfranka's setLoad: docs/controller.md) - off: the paper's controllers");
  flags.add("stiffness-tank", "on", "on: K changes are paid from an energy tank per arm, so no STIFFNESS stream injects energy beyond its budget (docs/controller.md) - off: the paper's controller");
  flags.add("k", "", "default stiffness kx,ky,kz,kphi,ktheta,kpsi before any STIFFNESS message (default 1500,1500,1500,150,150,150)");
  flags.add("duration", "0", "hold mode: stop after this many simulated seconds (0: until SIGINT/SIGTERM)");
  flags.add("await-stiffness", "0", "lockstep with a policy: at every N-th tick wait for the STIFFNESS decided from that state (N = the policy's period in ticks; 0: never)");
  flags.add("state-timeout-ms", "0", "exit with an error when no ARM_STATE arrives for this long (0: wait)");
  davil::add_realtime_flags(flags);
  davil::add_run_id_flag(flags);
  flags.add("fast-url", "", "the sim's --fast-url: ARM_STATE in, TORQUE_CMD and the full-rate CONTROLLER_STATUS out on it");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  return davil::run_process("controller", [&](const std::atomic<bool>& stop) {
    davil::realtime_from_flags(flags, "controller");
    o.lcm_url = flags.str("lcm-url");
    o.mode = davil::parse_control_mode(flags.str("mode"));
    o.solver = flags.str("solver");
    o.limit_rows = davil::parse_limit_rows(flags.str("limit-rows"));
    o.task_space = davil::parse_task_space(flags.str("task-space"));
    o.stiffness_tank = flags.on_off("stiffness-tank");
    o.posture = davil::parse_posture(flags.str("posture"));
    o.load_feedforward = flags.on_off("load-feedforward");
    o.loop_delay_ticks = int(flags.integer("loop-delay-ticks", 0, 1000));
    o.bandwidth_max = davil::parse_bandwidth(flags.str("bandwidth"));
    if (!flags.str("k").empty()) o.default_k = davil::parse_stiffness(flags.str("k"));
    o.duration_s = flags.num("duration", 0, 1e9);
    o.state_timeout_ms = flags.integer("state-timeout-ms", 0, 86400000);
    o.await_stiffness = flags.integer("await-stiffness", 0, 1000000);
    o.run_id = davil::run_id_from_flags(flags);
    o.fast_url = flags.str("fast-url");
    return davil::run_controller_node(o, stop);
  });
}
