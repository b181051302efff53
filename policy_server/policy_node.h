// PolicyNode: the policy_server process's LCM face. For every episode it publishes STIFFNESS
// at `rate_hz` of simulated time (every 1000/rate_hz ticks of ARM_STATE, so it follows the sim
// in lockstep or real time), with K from a StiffnessSource reset with the episode's task seed:
// "fixed" (one K) or "uniform" (the OIC baseline: each axis drawn once per episode). The
// learned PPO policy is another source (Learning issue).
#pragma once
#include <atomic>
#include <string>

#include "controller/stiffness_source.h"

namespace davil {

struct PolicyNodeOptions {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string source = "uniform";  // fixed | uniform
  Vector6d fixed_k = default_stiffness();
  double rate_hz = 50;
};

int run_policy_node(const PolicyNodeOptions& options, const std::atomic<bool>& stop);

}  // namespace davil
