// PolicyNode: the policy_server process's LCM face. For every episode it publishes STIFFNESS
// at the policy rate of simulated time (every period ticks of ARM_STATE, so it follows the sim
// in lockstep or real time), with K from one of three sources:
//   policy  - a trained policy file (--policy): the observation built from ARM_STATE, the
//             episode's PLAN (the reference the controller samples) and its TASK_REQUEST (the
//             mass is in the plan), each axis' most likely bin - the same decision as
//             run_episodes --policy for the same state, bit for bit;
//   fixed   - one K;  uniform - the OIC baseline (each axis drawn once per episode from the
//             task seed).
// The policy's inference time per decision is reported on HEALTH (latency fields).
#pragma once
#include <memory>

#include "node/lcm_node.h"
#include <atomic>
#include <string>

#include "policy/stiffness_source.h"

namespace davil {

struct PolicyNodeOptions {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  StiffnessSourceKind source = StiffnessSourceKind::kUniform;
  Vector6d fixed_k = default_stiffness();
  std::string policy_file;         // source policy
  double rate_hz = 50;             // fixed and uniform; a policy file names its own rate
  int64_t run_id = 0;              // the group's run id (node/run_id.h); 0: the first run heard
};

int run_policy_node(const PolicyNodeOptions& options, const std::atomic<bool>& stop);
// The same node, for driving its handlers directly (LcmNode::deliver).
std::unique_ptr<LcmNode> make_policy_node(const PolicyNodeOptions& options);

}  // namespace davil
