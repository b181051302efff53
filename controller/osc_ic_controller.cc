#include "controller/osc_ic_controller.h"

namespace davil {

void OscIcController::compute(const ControlInput& in, ControlOutput* out) {
  model_.compute(in.q, in.qd, in.finger_width, &dyn_);
  add_held_load(in, &dyn_);
  for (int a = 0; a < 2; ++a) {
    const ArmDynamics& d = dyn_[a];
    Vector7d q = in.q.segment<7>(7 * a), qd = in.qd.segment<7>(7 * a);
    impedance_terms(d, qd, in.ref.ee[a], in.K[a], &terms_);
    Vector7d posture = cfg_.k_null.cwiseProduct(q_ref_.segment<7>(7 * a) - q) - 2.0 * cfg_.k_null.cwiseSqrt().cwiseProduct(qd);
    Eigen::Matrix<double, 7, 6> Jbar = terms_.M_inv * d.J.transpose() * terms_.Lambda;
    Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Identity() - d.J.transpose() * Jbar.transpose();
    out->tau.segment<7>(7 * a) = d.J.transpose() * terms_.f + d.h + N * (d.M * posture);
    out->D[a] = terms_.D;
    out->ee_error[a] = terms_.e;
    out->ee_error_rate[a] = terms_.ed;
    out->x[a] = Pose::from(d.tool);
  }
  command_gripper_without_qp(in, out);
}

}  // namespace davil
