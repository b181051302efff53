// trajectory: publishes the pick-and-place plan for each TASK_REQUEST, over LCM.

#include "node/flags.h"
#include "node/process.h"
#include "node/run_id.h"
#include "trajectory/trajectory_node.h"

int main(int argc, char** argv) {
  davil::Flags flags("trajectory", "Answers TASK_REQUEST with a PLAN (grasp, pick, place), republished at 2 Hz.");
  davil::TrajectoryNodeOptions o;
  flags.add("lcm-url", o.lcm_url, "LCM bus (keep ttl=0: traffic stays on this host)");
  flags.add("grasps", "", "grasp table (default: <models dir>/grasps.txt)");
  davil::add_run_id_flag(flags);
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  return davil::run_process("trajectory", [&](const std::atomic<bool>& stop) {
    o.lcm_url = flags.str("lcm-url");
    o.grasps_path = flags.str("grasps");
    o.run_id = davil::run_id_from_flags(flags);
    return davil::run_trajectory_node(o, stop);
  });
}
