// trajectory: publishes the pick-and-place plan for each TASK_REQUEST, over LCM.
#include <atomic>
#include <csignal>
#include <cstdio>

#include "node/flags.h"
#include "trajectory/trajectory_node.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  davil::Flags flags("trajectory", "Answers TASK_REQUEST with a PLAN (grasp, pick, place), republished at 2 Hz.");
  davil::TrajectoryNodeOptions o;
  flags.add("lcm-url", o.lcm_url, "LCM bus (keep ttl=0: traffic stays on this host)");
  flags.add("grasps", "", "grasp table (default: <models dir>/grasps.txt)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    o.lcm_url = flags.str("lcm-url");
    o.grasps_path = flags.str("grasps");
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    return davil::run_trajectory_node(o, g_stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trajectory: %s\n", e.what());
    return 2;
  }
}
