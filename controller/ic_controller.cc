#include "controller/ic_controller.h"

#include <cmath>

namespace davil {

void IcController::compute(const ControlInput& in, ControlOutput* out) {
  model_.compute(in.q, in.qd, in.finger_width, &dyn_);
  add_held_load(in, &dyn_);
  for (int a = 0; a < 2; ++a) {
    const ArmDynamics& d = dyn_[a];
    Vector7d q = in.q.segment<7>(7 * a), qd = in.qd.segment<7>(7 * a);
    const Motion& ref = in.ref.ee[a];
    Vector6d e;
    e.head<3>() = ref.pose.p - d.tool.translation();
    e.tail<3>() = rotation_error(ref.pose.q, Eigen::Quaterniond(d.tool.linear()));
    Vector6d ed = ref.twist - d.J * qd;
    const Vector6d& k = in.K[a];  // >= 0: checked where it enters (stiffness_fault)
    Vector6d damping = 2.0 * k.cwiseSqrt();
    Vector6d f = k.cwiseProduct(e) + damping.cwiseProduct(ed);
    Matrix6d JJt = d.J * d.J.transpose() + cfg_.pinv_damping * cfg_.pinv_damping * Matrix6d::Identity();
    Eigen::Matrix<double, 7, 6> J_pinv = d.J.transpose() * JJt.ldlt().solve(Matrix6d::Identity());
    Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Identity() - d.J.transpose() * J_pinv.transpose();
    Vector7d posture = cfg_.k_null * (q_ref_.segment<7>(7 * a) - q) - 2.0 * std::sqrt(cfg_.k_null) * qd;
    out->tau.segment<7>(7 * a) = d.J.transpose() * f + d.h + N * posture;
    out->D[a] = damping.asDiagonal();
    out->ee_error[a] = e;
    out->ee_error_rate[a] = ed;
    out->x[a] = Pose::from(d.tool);
  }
  command_gripper_without_qp(in, out);
}

}  // namespace davil
