#include "env/scored_stiffness.h"

#include "controller/task_controller.h"

namespace davil {

void ScoredStiffness::reset(uint64_t episode_seed) {
  inner_.reset(episode_seed);
  started_ = false;
}

StiffnessPair ScoredStiffness::decide(const ArmStateView& s, const TaskController& ctl) {
  if (!started_) {
    reward_.reset(ctl.plan().phases.back().end);
    started_ = true;
  }
  const StiffnessPair k = inner_.decide(s, ctl);
  if (clock_.due(s.tick)) {
    reward_.stretch(ctl.metrics(), s.object);
    reward_.ema_penalty(k[0]);
  }
  return k;
}

}  // namespace davil
