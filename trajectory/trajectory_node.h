// TrajectoryNode: the trajectory process's LCM face. On TASK_REQUEST it waits for the first arm
// state of that episode (the reset, tick 0: the hands' start poses), builds the plan and publishes
// it on PLAN, then republishes it at 2 Hz for late joiners. Bad tasks are reported on HEALTH
// and stderr, never fatal.
#pragma once
#include <memory>

#include "node/lcm_node.h"
#include <atomic>
#include <string>

namespace davil {

struct TrajectoryNodeOptions {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string grasps_path;  // default: <models dir>/grasps.txt
  int64_t run_id = 0;       // the group's run id (node/run_id.h); 0: the first run heard
};

int run_trajectory_node(const TrajectoryNodeOptions& options, const std::atomic<bool>& stop);
// The same node, for driving its handlers directly (LcmNode::deliver).
std::unique_ptr<LcmNode> make_trajectory_node(const TrajectoryNodeOptions& options);

}  // namespace davil
