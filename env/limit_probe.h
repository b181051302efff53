// LimitProbe: how close an episode came to the robot's limits - the simulated joint positions and
// velocities and the commanded torques, each tick - and how often the QP's row families were
// active (a multiplier > 0 on a tick whose full QP solved). For the closed-loop limit tests and
// tools/hurried_limits, on plans made faster than the arms can follow (hurry).
#pragma once
#include "env/episode_runner.h"

namespace davil {

struct LimitReport {
  int64_t ticks = 0;
  int full_qp = 0;        // ticks whose full QP (with its cuts) solved: no fallback rung
  int box_active = 0;     // of those, with a joint position/velocity/braking row active
  int torque_active = 0;  // with a torque (or torque rate) row active
  // Worst excess over a limit on any joint and tick: q in rad past it, qd and tau as a share of it
  // (negative: the margin left).
  double worst_q = -1e9, worst_qd = -1e9, worst_tau = -1e9;
  bool dropped = false;
};

// Every stage of the plan in 1/factor of its time.
void hurry(PlanTiming* timing, double factor);

// Sets c's on_controller, on_command and on_tick hooks (replacing any) to fill *out while the
// episode runs with a QP law; call finish() with the result afterwards.
class LimitProbe {
 public:
  LimitProbe(const DualArmModel& model, EpisodeConfig* c);
  const LimitReport& finish(const EpisodeResult& r);
  const LimitReport& report() const { return report_; }

 private:
  const DualArmModel& model_;
  LimitReport report_;
};

}  // namespace davil
