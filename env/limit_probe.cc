#include "env/limit_probe.h"

#include <algorithm>

#include "controller/qp_controller.h"

namespace davil {

void hurry(PlanTiming* t, double f) {
  t->move /= f, t->approach /= f, t->close /= f;
  t->pick /= f, t->place /= f, t->settle /= f, t->lift_time /= f;
}

LimitProbe::LimitProbe(const DualArmModel& model, EpisodeConfig* c) : model_(model) {
  c->on_controller = [this](TaskController& ctl) {
    auto* qp = dynamic_cast<QpController*>(&ctl.law());
    if (!qp || qp->last_fallback_level() != 0) return;
    ++report_.full_qp;
    const Eigen::VectorXd& l = qp->last_lambda();
    if (l.size() < 56) return;  // rows: 28 joint box, 28 torque, then the distance cuts
    if (l.head(28).maxCoeff() > 1e-9) ++report_.box_active;
    if (l.segment(28, 28).maxCoeff() > 1e-9) ++report_.torque_active;
  };
  c->on_command = [this](int64_t, const PlanSample&, ControlOutput& cmd) {
    for (int a = 0; a < 2; ++a) {
      const ArmLimits& l = model_.arm(a).limits();
      for (int j = 0; j < 7; ++j) report_.worst_tau = std::max(report_.worst_tau, std::abs(cmd.tau[7 * a + j]) / l.tau_max[j] - 1);
    }
  };
  c->on_tick = [this](int64_t, const PlanSample&, const Scene& s) {
    const Vector14d q = s.joint_positions(), qd = s.joint_velocities();
    for (int a = 0; a < 2; ++a) {
      const ArmLimits& l = model_.arm(a).limits();
      for (int j = 0; j < 7; ++j) {
        const int i = 7 * a + j;
        report_.worst_q = std::max({report_.worst_q, q[i] - l.q_max[j], l.q_min[j] - q[i]});
        report_.worst_qd = std::max(report_.worst_qd, std::abs(qd[i]) / l.qd_max[j] - 1);
      }
    }
  };
}

const LimitReport& LimitProbe::finish(const EpisodeResult& r) {
  report_.ticks = r.ticks;
  report_.dropped = r.metrics.dropped();
  return report_;
}

}  // namespace davil
