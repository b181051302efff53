// sim_server: MuJoCo physics for the two arms and the object, over LCM.

#include "node/flags.h"
#include "node/process.h"
#include "node/realtime.h"
#include "node/run_id.h"
#include "sim_server/sim_node.h"

int main(int argc, char** argv) {
  davil::Flags flags("sim_server",
                     "Simulates both Panda arms and one object; publishes ARM_STATE and HEALTH, applies "
                     "TORQUE_CMD, resets on TASK_REQUEST.");
  davil::SimNodeOptions o;
  flags.add("lcm-url", o.lcm_url, "LCM bus (keep ttl=0: traffic stays on this host)");
  flags.add("object", o.scene.object, "object in the scene: chair, crate, laptop, monitor, stockpot, stool");
  flags.add("mass", "1", "object mass in kg: 0.5, 1, 2.5 or 5");
  flags.add("models-dir", o.scene.models_dir, "directory holding scene_<object>.xml");
  flags.add("condition", "ideal", "ideal (the paper's simulation) or real (joint friction, state noise, one tick of actuation delay)");
  flags.add_bool("lockstep", "step only when the command answering the last state arrives");
  flags.add("timeout-ms", "10000", "lockstep: exit with an error after this long without a valid command");
  flags.add("stale-ms", std::to_string(davil::kStaleTicks), "real-time: fall back to gravity compensation + damping after this command age");
  flags.add("duration", "0", "stop after this many simulated seconds (0: run until SIGINT/SIGTERM)");
  davil::add_realtime_flags(flags);
  davil::add_run_id_flag(flags);
  flags.add("fast-url", "", "a second bus for ARM_STATE and TORQUE_CMD at 1 kHz (the controller's --fast-url); the main bus then gets every 10th state");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  return davil::run_process("sim_server", [&](const std::atomic<bool>& stop) {
    davil::realtime_from_flags(flags, "sim_server");
    o.lcm_url = flags.str("lcm-url");
    o.scene.object = flags.str("object");
    o.scene.mass = flags.num("mass");
    o.scene.models_dir = flags.str("models-dir");
    o.condition = davil::ArmCondition::by_name(flags.str("condition"));
    o.lockstep = flags.on("lockstep");
    o.timeout_ms = flags.integer("timeout-ms", 1, 86400000);
    o.stale_ms = flags.integer("stale-ms", 1, 60000);
    o.duration_s = flags.num("duration", 0, 1e9);
    o.run_id = davil::run_id_from_flags(flags);
    o.fast_url = flags.str("fast-url");
    return davil::run_sim_node(o, stop);
  });
}
