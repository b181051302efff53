// LcmNode: one process's LCM face (sim_server, controller, trajectory, policy_server), built by
// its make_*_node factory. run() is the process loop; deliver() hands bytes to the node's
// handlers as if they had arrived on a channel, without a socket - the fuzz targets drive every
// handler that acts on a decoded message this way (tests/fuzz/).
#pragma once
#include <atomic>
#include <string>

namespace davil {

class LcmNode {
 public:
  virtual ~LcmNode() = default;
  virtual int run(const std::atomic<bool>& stop) = 0;
  // Through the node's own safe decode and handler guard; then handles whatever the node
  // published to its own bus (so a memq:// bus never grows).
  virtual void deliver(const std::string& channel, const void* data, int size) = 0;
};

}  // namespace davil
