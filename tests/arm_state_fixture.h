// A plausible ARM_STATE for driving a node's handlers (LcmNode::deliver) in a test, and the
// delivery of any LCM message as its encoded bytes.
#pragma once
#include <davil/arm_state_t.hpp>

#include <cstdint>
#include <vector>

#include "node/lcm_node.h"

namespace davil::test {

inline arm_state_t arm_state(int64_t run_id, int64_t episode, int64_t tick, int64_t utime, double q0 = 0.1) {
  arm_state_t s{};
  s.utime = utime;
  s.run_id = run_id;
  s.tick = tick;
  s.episode = episode;
  s.sim_time = tick * 1e-3;
  s.num_joints = 14;
  s.q.assign(14, 0.0);
  s.qd.assign(14, 0.0);
  s.tau.assign(14, 0.0);
  const double home[7] = {0, -0.4, 0, -2.2, 0, 1.8, 0.8};
  for (int i = 0; i < 14; ++i) s.q[i] = home[i % 7];
  s.q[0] = q0;
  for (int a = 0; a < 2; ++a) {
    s.tool_pose[a][3] = 1;
    s.finger_width[a] = 0.08;
  }
  s.object_pose[3] = 1;
  return s;
}

template <class M>
void deliver(LcmNode& node, const char* channel, const M& m) {
  std::vector<uint8_t> b(size_t(m.getEncodedSize()));
  m.encode(b.data(), 0, int(b.size()));
  node.deliver(channel, b.data(), int(b.size()));
}

}  // namespace davil::test
