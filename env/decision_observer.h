// DecisionObserver: what watches a learned policy's decisions in an episode from outside the
// stiffness source (PolicyStiffness): training's reward and rollout (RolloutRecorder), a
// profiler. The source only decides; what is made of its decisions is the observer's.
#pragma once
#include <Eigen/Dense>

#include "controller/task_controller.h"
#include "policy/policy.h"

namespace davil {

class DecisionObserver {
 public:
  virtual ~DecisionObserver() = default;
  // The episode's first decision is about to be made; ctl holds the episode's plan.
  virtual void start(const TaskController& ctl) = 0;
  // Decision d was made from state s (raw_obs: the observation as built) in the episode ctl runs.
  virtual void decided(const ArmStateView& s, const TaskController& ctl, const PolicyDecision& d, const Eigen::VectorXd& raw_obs) = 0;
};

}  // namespace davil
